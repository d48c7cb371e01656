// smooth/worst_patch.hpp: the patch step lifts the worst element of a mesh as placed, never lowers the minimum,
// and keeps every constraint of the node-by-node sweeps (edge floors, home cells, sliding nodes in their facets
// and on the map of their parameters), on a uniform grid and a spherical shell sector, and a 2D cylindrical shell.
#include <doctest/doctest.h>

#include <array>
#include <memory>
#include <string>

#include "common/check/external/check_refinement.hpp"
#include "common/check/smoothing.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "common/smooth/worst_patch.hpp"
#include "support/region_case.hpp"

using namespace pillow;
using pillow_test::RegionCase;
using pillow_test::Warp;

namespace {

/// The patch step on the scattered cells as placed: it lifts the minimum, and every constraint holds.
template <int D>
void check_patch_step(Warp warp) {
  CAPTURE(D);
  CAPTURE(std::string(pillow_test::to_string(warp)));
  const RegionCase<D> rc = pillow_test::scattered_cells<D>(warp);
  const auto grid = std::make_shared<const StructuredGrid<D>>(rc.grid());
  const UniformRefinementZone<D> z = rc.zone();
  Mesh<D> mesh = two_refine(grid, z, RefinementOptions{}).mesh;
  SmoothingProblem<D> p = smoothing_problem(mesh, SmoothScope::All);
  const double before = p.global_min();
  REQUIRE(before > 0);
  REQUIRE(before < kOptimizeEnough);
  const std::vector<Point<D>> x0 = p.x;
  const int improved = optimize_worst_patches(p, SmoothOptions{});
  const double after = p.global_min();
  INFO("minimum ", before, " -> ", after, ", patches that rose: ", improved);
  CHECK(improved >= 1);
  CHECK(after >= before + kPatchGain);
  int sliding_moved = 0;
  for (NodeId n = 0; n < p.node_count(); ++n) {
    const auto i = static_cast<std::size_t>(n);
    CAPTURE(n);
    CHECK(p.edges_long_enough(n));
    CHECK(p.centroids_kept(n));
    if (!p.free[i] && !p.slide[i]) CHECK(p.x[n] == x0[i]);  // fixed nodes stay
    if (p.slide[i]) {
      CHECK(p.in_own_facet(n, p.u[n]));
      CHECK((p.x[n] - grid->map(p.u[n])).norm() <= 1e-12);
      sliding_moved += p.x[n] != x0[i];
    }
  }
  // A uniform grid's sides are flat: no sliding node; on a shell the patch moves sliding nodes too.
  CHECK((warp == Warp::Uniform ? sliding_moved == 0 : sliding_moved > 0));
  // Written back as smooth() does, the mesh passes S1 and `pillowref check`.
  const std::vector<Point<D>> points = mesh.points();
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    if (p.x[n] != mesh.x(n)) {
      if (p.slide[static_cast<std::size_t>(n)])
        mesh.place(n, p.u[n]);
      else
        mesh.move_physical(n, p.x[n]);
    }
  const check::Report s1 = check::smoothing_preserved(points, mesh);
  CHECK_MESSAGE(s1.ok, s1.first);
  const auto ext = check::check_refinement(mesh, z);
  CHECK_MESSAGE(ext.ok(), check::to_text(ext));
}

}  // namespace

TEST_CASE("worst patch: the worst element of a mesh as placed rises, and every smoothing constraint holds") {
  check_patch_step<3>(Warp::Uniform);
  check_patch_step<3>(Warp::SphericalShell);
  check_patch_step<2>(Warp::CylindricalShell);
}

TEST_CASE("worst patch: a mesh whose elements are all good enough is left as it is") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{4, 4});
  const Mesh<2> mesh(grid);  // the grid itself: every corner square
  SmoothingProblem<2> p = smoothing_problem(mesh, SmoothScope::All);
  REQUIRE(p.global_min() >= kOptimizeEnough);
  const std::vector<Point<2>> x0 = p.x;
  CHECK(optimize_worst_patches(p, SmoothOptions{}) == 0);
  CHECK(p.x == x0);
}
