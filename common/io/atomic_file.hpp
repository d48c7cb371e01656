#pragma once
/// @file atomic_file.hpp
/// Write a file completely or not at all: the text goes to a temporary file
/// beside the target, which is renamed over it only once it is fully written
/// and closed, so a failure never leaves a half-written output.

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pillow::io {

inline void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-pillowref";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot move the finished file into place");
  }
}

}  // namespace pillow::io
