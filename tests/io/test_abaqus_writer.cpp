// io/abaqus_writer.hpp: 1-based labels in C3D8 order and the URZ set.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;


TEST_CASE("Abaqus: 1-based labels in C3D8 order and the URZ element set") {
  const auto r = small_refinement<3>();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  z.set_box({1, 1, 1}, {2, 2, 2}, true);
  const std::string text =
      io::to_abaqus<3>(io::MeshArrays<3>{r.mesh.points(), r.mesh.elements()}, io::cell_fields(r.mesh, z));
  const auto at = text.find("*ELEMENT, TYPE=C3D8, ELSET=ALL\n");
  REQUIRE(at != std::string::npos);
  std::istringstream in(text.substr(at + 31));
  long label = 0;
  char comma = 0;
  in >> label >> comma;
  CHECK(label == 1);
  const auto perm = corner_of_format_vertex<3>(VertexOrder::Abaqus);
  for (int v = 0; v < 8; ++v) {
    long n = 0;
    in >> n;
    if (v < 7) in >> comma;
    CHECK(n == r.mesh.element(0)[perm[v]] + 1);
  }
  CHECK(text.find("*ELSET, ELSET=URZ\n") != std::string::npos);
}
