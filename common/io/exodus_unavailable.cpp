/// @file exodus_unavailable.cpp
/// The Exodus II writer of a build without libexodusii (CMake did not find
/// exodusII.h and the library): it says so.

#include <stdexcept>

#include "exodus_writer.hpp"

namespace pillow::io {

bool exodus_available() { return false; }

void write_exodus_file(const std::string& path, const std::string&, int, const std::vector<double>&,
                       const std::vector<int>&, const CellFields&) {
  throw std::runtime_error(path + ": this pillowref was built without Exodus II (install libexodusii-dev and rebuild)");
}

}  // namespace pillow::io
