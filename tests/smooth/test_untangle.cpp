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

using namespace pillow;
namespace {
template <int D>
double min_sj(const Mesh<D>& m) {
  double q = 2;
  for (ElementId e = 0; e < m.element_count(); ++e) q = std::min(q, element_scaled_jacobian(m, e));
  return q;
}

/// Smooth a copy of `mesh` and check everything a smoother promises.
template <int D>
void check_smoother(const Mesh<D>& refined, SmoothMethod method, SmoothScope scope) {
  Mesh<D> mesh = refined;
  SmoothOptions o;
  o.method = method;
  o.scope = scope;
  const std::vector<Point<D>> before = mesh.points();
  const double q0 = min_sj(mesh);
  const SmoothReport r = smooth(mesh, o);
  CAPTURE(std::string(to_string(method)));
  CHECK(min_sj(mesh) >= q0);
  CHECK(r.min_scaled_jacobian_after == doctest::Approx(min_sj(mesh)));
  CHECK(check::positive_jacobians(mesh).ok);
  CHECK(check::conformal(mesh).ok);
  const check::Report s1 = check::smoothing_preserved(before, mesh);
  CHECK_MESSAGE(s1.ok, s1.first);
  const auto& grid = mesh.grid();
  int moved = 0;
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    moved += mesh.x(n) != before[n];
    int planes = 0;
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(n), a, side)) {
          ++planes;
          CHECK(mesh.x(n)[a] == (side ? grid.extent(a) : 0));  // uniform grid: the plane x_a = 0 or n_a
        }
    if (planes >= 2) CHECK(mesh.x(n) == before[n]);
    if (scope == SmoothScope::Created && n < grid.node_count()) CHECK(mesh.x(n) == before[n]);
  }
  CHECK(moved > 0);
}
}  // namespace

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
