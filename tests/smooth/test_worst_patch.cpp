// smooth/worst_patch.hpp: the patch step lifts the worst element of a mesh as placed, never lowers the minimum,
// and keeps every constraint of the node-by-node sweeps (edge floors, home cells, sliding nodes in their facets
// and on the map of their parameters), on a uniform grid and on a spherical shell sector.
#include <doctest/doctest.h>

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

/// Scattered cells of a 6 x 6 x 4 grid: single cells, diagonal neighbours, one on the outer side.
RegionCase<3> scattered(Warp warp) {
  RegionCase<3> rc;
  rc.extents = {6, 6, 4};
  rc.warp = warp;
  rc.selected.assign(static_cast<std::size_t>(rc.cell_count()), 0);
  for (const Index<3>& c :
       {Index<3>{1, 1, 1}, Index<3>{2, 2, 1}, Index<3>{5, 3, 2}, Index<3>{3, 4, 2}, Index<3>{2, 3, 3}})
    rc.selected[static_cast<std::size_t>(c[0] + 6 * (c[1] + 6 * c[2]))] = 1;
  return rc;
}

}  // namespace

TEST_CASE("worst patch: the worst element of a mesh as placed rises, and every smoothing constraint holds") {
  for (Warp warp : {Warp::Uniform, Warp::SphericalShell}) {
    CAPTURE(std::string(pillow_test::to_string(warp)));
    const RegionCase<3> rc = scattered(warp);
    const auto grid = std::make_shared<const StructuredGrid<3>>(rc.grid());
    const UniformRefinementZone<3> z = rc.zone();
    Mesh<3> mesh = two_refine(grid, z, RefinementOptions{}).mesh;
    SmoothingProblem<3> p = smoothing_problem(mesh, SmoothScope::All);
    const double before = p.global_min();
    REQUIRE(before > 0);
    REQUIRE(before < kOptimizeEnough);
    const std::vector<Point<3>> x0 = p.x;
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
    // A uniform grid's sides are flat: no sliding node; on the shell the patch moves sliding nodes too.
    CHECK((warp == Warp::Uniform ? sliding_moved == 0 : sliding_moved > 0));
    // Written back as smooth() does, the mesh passes S1 and `pillowref check`.
    const std::vector<Point<3>> points = mesh.points();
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
