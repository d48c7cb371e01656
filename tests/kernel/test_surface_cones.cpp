// kernel/surface_cones.hpp and facet_normals.hpp: the nodes of F with the
// inward corner normals of their faces, and the axes a duplicate may move
// along (none held at a domain plane that F does not cover there).
#include <doctest/doctest.h>

#include "common/kernel/pillow_surface.hpp"
#include "common/kernel/surface_cones.hpp"
#include "kernel_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("surface cones of one interior cell: 8 nodes, 3 inward normals each, every axis free") {
  const Mesh<3> m = grid_mesh<3>({4, 4, 4});
  Marks marks;
  const auto s = elements_of<3>(m, {{2, 1, 1}}, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 2, 2});
  REQUIRE(f.size() == 6);
  const SurfaceCones<3> cones = surface_cones(m, f);
  REQUIRE(cones.nodes.size() == 8);
  for (std::size_t i = 0; i < cones.nodes.size(); ++i) {
    CHECK(cones.normals[i].size() == 3);
    CHECK(cones.free_axes[i] == 0b111);
    // Every inward normal points from the node into the cell [2,3]x[1,2]x[1,2].
    const Point<3> into = Point<3>(2.5, 1.5, 1.5) - m.param(cones.nodes[i]);
    for (const Point<3>& n : cones.normals[i]) {
      CHECK(n.norm() == doctest::Approx(1.0));
      CHECK(n.dot(into) > 0);
    }
  }
  CHECK(cones.slot(cones.nodes[3]) == 3);
  CHECK(cones.slot(-5) == -1);
}

TEST_CASE("surface cones at the domain boundary: a node on a plane F does not cover there slides in it") {
  // Cell (0, 1, 1) against the plane x = 0, in pass X2 (axis 1): F has no face on x = 0.
  const Mesh<3> m = grid_mesh<3>({4, 4, 4});
  Marks marks;
  const auto s = elements_of<3>(m, {{0, 1, 1}}, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{1, 0, 2});
  CHECK(f.size() == 5);  // the face on x = 0 is normal to axis 1's neighbour, not pillowed
  const SurfaceCones<3> cones = surface_cones(m, f);
  for (std::size_t i = 0; i < cones.nodes.size(); ++i)
    CHECK(cones.free_axes[i] == (m.param(cones.nodes[i])[0] == 0 ? 0b110u : 0b111u));
}

TEST_CASE("facet normals: inward, unit, the corner normal equal to the mean on a flat facet") {
  const Mesh<2> m = grid_mesh<2>({2, 2});
  for (int f = 0; f < Cube<2>::facets; ++f) {
    const Point<2> mean = inward_facet_normal(m, 0, f);
    CHECK(mean.norm() == doctest::Approx(1.0));
    CHECK(mean[Cube<2>::facet_axis(f)] == (Cube<2>::facet_side(f) ? -1.0 : 1.0));  // into the cell [0,1]^2
    CHECK(inward_corner_normal(m, 0, f, 0, mean).isApprox(mean));
  }
}
