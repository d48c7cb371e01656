// app/input_mesh.hpp: a mesh file is refused before it is read when its
// estimate is over the memory limit, naming the estimate and the option.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "common/app/input_mesh.hpp"

using namespace pillow;

TEST_CASE("reading a mesh named on the command line: the memory limit, the kind of file") {
  const auto path = std::filesystem::temp_directory_path() / "pillowref-test-input-mesh.vtk";
  {
    std::ofstream o(path);
    o << "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 1 1 0\nCELLS 1 5\n4 0 1 3 2\nCELL_TYPES 1\n9\n";
  }
  CHECK(app::read_input_mesh(path.string(), "", false).cells.size() == 1);
  CHECK_THROWS_WITH(app::read_input_mesh(path.string(), "1M", false), doctest::Contains("needs about"));
  CHECK_THROWS_WITH(app::read_input_mesh(path.string(), "1M", false), doctest::Contains("--max-memory"));
  CHECK_THROWS_WITH(app::read_input_mesh("/no/such/file.vtu", "", false), doctest::Contains("cannot open"));
}
