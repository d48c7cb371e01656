// smooth/untangle.hpp: the untangler repairs an inverted node, boundary untouched.
#include <doctest/doctest.h>

#include <memory>

#include "common/check/conformity.hpp"
#include "common/check/jacobian.hpp"
#include "common/check/smoothing.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "src2d/thesis_figures.hpp"
#include "src3d/table_3_1.hpp"
#include "src3d/table_3_1_shapes.hpp"
#include "support/mesh_measures.hpp"
#include "smooth/check_smoother.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("the untangler repairs an inverted node of a grid, boundary untouched") {
  const StructuredGrid<3> grid({4, 4, 4});
  Mesh<3> mesh(std::make_shared<const StructuredGrid<3>>(grid));
  const NodeId inner = static_cast<NodeId>(grid.node_id({2, 2, 2}));
  mesh.move_physical(inner, Point<3>(3.4, 2.1, 1.8));  // past its +x neighbour's plane
  int inverted = 0;
  for (ElementId e = 0; e < mesh.element_count(); ++e) inverted += nonpositive_corners<3>(corner_points(mesh, e)) > 0;
  REQUIRE(inverted > 0);
  const std::vector<Point<3>> before = mesh.points();
  SmoothOptions o;
  o.method = SmoothMethod::Optimize;
  o.scope = SmoothScope::All;
  const SmoothReport r = smooth(mesh, o);
  CHECK(r.untangle_left == 0);
  CHECK(check::positive_jacobians(mesh).ok);
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    for (int a = 0; a < 3; ++a)
      if (grid.on_boundary(mesh.param(n), a, 0) || grid.on_boundary(mesh.param(n), a, 1))
        CHECK(mesh.x(n)[a] == before[n][a]);
  CHECK(r.min_scaled_jacobian_after > 0.5);
}
