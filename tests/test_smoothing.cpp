// Smoothers (common/smooth/): they never lower the minimum scaled Jacobian,
// never invert an element, keep boundary nodes on their boundary planes
// (fixed on boundary edges and corners), keep original nodes with the
// "created" scope, and the untangler repairs an inverted mesh. The boundary
// and measure facts are checked here directly, besides claim S1.
#include <doctest/doctest.h>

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

TEST_CASE("smoothers keep validity, boundary and minimum: 3D corner region and 2D example") {
  // A 3x3x3 region in a grid corner: its transition zone runs along three
  // boundary planes, their edges and the corner.
  const StructuredGrid<3> grid({7, 7, 7});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({0, 0, 0}, {3, 3, 3}, true);
  const auto r3 = two_refine(grid, z, RefinementOptions{});
  for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Optimize})
    for (SmoothScope s : {SmoothScope::Created, SmoothScope::All}) check_smoother(r3.mesh, m, s);

  for (const auto& shape : thesis_figures_2d())
    if (shape.name == "example-2d") {
      const StructuredGrid<2> g2(shape.grid);
      const auto r2 = two_refine(g2, shape.zone(), RefinementOptions{});
      for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Optimize})
        check_smoother(r2.mesh, m, SmoothScope::All);
    }
}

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

// Issue 4's targets, from the figures typed in table_3_1_reference() (thesis
// Table 3-1): Alternative D after the default smoothing beats the thesis's
// after-smoothing value and Cubit's 3-refinement on every shape, and reaches
// 0.5 on the cube and the stair; before smoothing B and D beat the thesis's
// before-smoothing value, except B on the tripod (a known miss, README).
TEST_CASE("Table 3-1 quality targets of issue 4") {
  const auto& ref = table_3_1_reference();
  const auto shapes = table_3_1_shapes();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const StructuredGrid<3> grid(shapes[k].grid);
    const auto zone = shapes[k].zone();
    CAPTURE(shapes[k].name);
    for (Alternative alt : {Alternative::B, Alternative::D}) {
      RefinementOptions opt;
      opt.alternative = alt;
      auto r = two_refine(grid, zone, opt);
      const int a = static_cast<int>(alt);
      const double before = min_sj(r.mesh);
      if (alt == Alternative::B && shapes[k].name == "tripod")
        CHECK(before > 0.33);  // below the thesis's 0.3919
      else
        CHECK(before > ref[k].thesis_min_sj_before[a]);
      if (alt != Alternative::D) continue;
      SmoothOptions o;  // the default: optimize
      o.scope = SmoothScope::All;
      smooth(r.mesh, o);
      const double after = min_sj(r.mesh);
      CHECK(after > ref[k].thesis_min_sj_after[a]);
      CHECK(after > ref[k].three_refinement_after);
      if (shapes[k].name == "cube" || shapes[k].name == "stair") CHECK(after >= 0.5);
    }
  }
}
