// io/gmsh_reader.hpp: hand-written MSH 2.2 and 4.1 files (tests/data/msh/).
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;


TEST_CASE("Gmsh 2.2 and 4.1 files by hand: tags kept, points ignored, hexes in internal order") {
  for (const char* name : {"two_hexes_v22.msh", "two_hexes_v41.msh"}) {
    const io::ReadMesh m = io::read_mesh(std::string(PILLOW_TEST_DATA) + "/msh/" + name);
    REQUIRE(m.dimension == 3);
    REQUIRE(m.cells.size() == 2);
    CHECK(m.lower_dimensional_cells == 1);  // the point element
    CHECK(m.cell_ids == std::vector<std::int64_t>{100, 101});
    CHECK(m.node_ids.front() == 10);
    // Internal corner c of the first hex is at (x, y, z) = bits of c.
    for (int c = 0; c < 8; ++c)
      for (int d = 0; d < 3; ++d)
        CHECK(m.points[static_cast<std::size_t>(m.cells[0][static_cast<std::size_t>(c)])][d] ==
              Cube<3>::coordinate(c, d));
  }
  const io::ReadMesh v4 = io::read_mesh(std::string(PILLOW_TEST_DATA) + "/msh/two_hexes_v41.msh");
  CHECK(v4.cell_data.at("weight") == std::vector<double>{0.5, 1.5});
}
