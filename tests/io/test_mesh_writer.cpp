// io/mesh_writer.hpp: what we write in each format we read back as the
// same mesh (points exactly, cells in the internal order, cell data).
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("round trips: VTK legacy and XML (ASCII, binary and zlib) and Gmsh 4.1 read back as the mesh written") {
  for (const auto enc : {io::Encoding::Ascii, io::Encoding::Binary, io::Encoding::Zlib}) {
    const std::string tag = enc == io::Encoding::Ascii ? "ascii" : enc == io::Encoding::Binary ? "binary" : "zlib";
    round_trip<3>("hex-" + tag + ".vtk", enc);
    round_trip<3>("hex-" + tag + ".vtu", enc);
    round_trip<2>("quad-" + tag + ".vtk", enc);
    round_trip<2>("quad-" + tag + ".vtu", enc);
  }
  round_trip<3>("hex.msh", io::Encoding::Ascii);
  round_trip<2>("quad.msh", io::Encoding::Ascii);
}
