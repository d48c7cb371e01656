// smooth/smooth.hpp and its smoothers: they never lower the minimum scaled
// Jacobian, never invert an element, keep boundary nodes on their planes
// (fixed on edges and corners), keep original nodes with the "created" scope.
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

