// smooth/laplace.hpp: a uniform grid is its own length-weighted Laplacian;
// a pushed node is pulled back toward its neighbours' mean.
#include <doctest/doctest.h>

#include <memory>

#include "common/smooth/smooth.hpp"

using namespace pillow;


// On a uniform grid every node already sits at the length-weighted mean of
// its edge neighbours, so the Laplacian must not move it. (optimize skips
// nodes whose corners are all nearly perfect, so it is not tested here.)
TEST_CASE("the Laplacian leaves a uniform grid as it is") {
  const StructuredGrid<2> grid({5, 4});
  Mesh<2> mesh(std::make_shared<const StructuredGrid<2>>(grid));
  const std::vector<Point<2>> before = mesh.points();
  SmoothOptions o;
  o.method = SmoothMethod::Laplace;
  o.scope = SmoothScope::All;
  const SmoothReport r = smooth(mesh, o);
  CHECK(r.movable_nodes == 4 * 3 + 2 * 4 + 2 * 3);  // interior nodes, and the non-corner boundary nodes that slide
  CHECK(mesh.points() == before);
}

TEST_CASE("the Laplacian pulls a pushed interior node back toward its neighbours") {
  const StructuredGrid<2> grid({4, 4});
  Mesh<2> mesh(std::make_shared<const StructuredGrid<2>>(grid));
  const NodeId inner = static_cast<NodeId>(grid.node_id({2, 2}));
  mesh.move_physical(inner, Point<2>(2.3, 2.2));
  SmoothOptions o;
  o.method = SmoothMethod::Laplace;
  o.scope = SmoothScope::All;
  smooth(mesh, o);
  CHECK((mesh.x(inner) - Point<2>(2, 2)).norm() < 0.2);
  CHECK((mesh.x(inner) - Point<2>(2, 2)).norm() < (Point<2>(2.3, 2.2) - Point<2>(2, 2)).norm());
}
