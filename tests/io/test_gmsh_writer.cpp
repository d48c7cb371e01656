// io/gmsh_writer.hpp: MSH 4.1 ASCII with one entity, 1-based tags, type 5
// hexes in Gmsh order, and each cell field an $ElementData view.
#include <doctest/doctest.h>

#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("Gmsh writer: the sections, the element type and the views") {
  const auto r = small_refinement<3>();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  const io::CellFields f = io::cell_fields(r.mesh, z);
  const std::string text = io::to_gmsh<3>(io::MeshArrays<3>{r.mesh.points(), r.mesh.elements()}, f);
  CHECK(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0) == 0);
  const std::string ne = std::to_string(r.mesh.element_count());
  CHECK(text.find("$Elements\n1 " + ne + " 1 " + ne + "\n3 1 5 " + ne + "\n") != std::string::npos);
  std::size_t views = 0;
  for (std::size_t at = text.find("$ElementData"); at != std::string::npos; at = text.find("$ElementData", at + 1)) ++views;
  CHECK(views == f.size());
  CHECK(text.find("\"original_cell\"") != std::string::npos);
}
