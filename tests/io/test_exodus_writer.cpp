// io/exodus_writer.hpp: Exodus II when the build has it, else a one-line error.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;


TEST_CASE("Exodus II: written when the build has it, else a one-line error and no file") {
  const auto r = small_refinement<3>();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  const std::string path = (scratch() / "hex.exo").string();
  std::filesystem::remove(path);
  if (io::exodus_available()) {
    io::write_mesh<3>(path, r.mesh, io::cell_fields(r.mesh, z));
    CHECK(std::filesystem::file_size(path) > 1000);
  } else {
    CHECK_THROWS_WITH(io::write_mesh<3>(path, r.mesh, io::cell_fields(r.mesh, z)),
                      doctest::Contains("built without Exodus II"));
    CHECK(!std::filesystem::exists(path));
  }
}
