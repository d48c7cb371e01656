// kernel/placement_patch.hpp: step 6 of node placement lifts the worst element of a refinement under placement's
// rules (grid nodes fixed, every other node in its parametric cell and on its grid planes, no edge shorter than
// before, no minimum lower, centroids in their cells), on a uniform grid and a spherical shell sector, and a 2D
// cylindrical shell; two_refine runs it after the final repair.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "common/check/claims.hpp"
#include "common/kernel/placement_patch.hpp"
#include "common/kernel/two_refinement.hpp"
#include "support/mesh_measures.hpp"
#include "support/placement_rules.hpp"
#include "support/region_case.hpp"

using namespace pillow;
using pillow_test::RegionCase;
using pillow_test::Warp;

namespace {

template <int D>
void check_step(Warp warp) {
  CAPTURE(D);
  CAPTURE(std::string(pillow_test::to_string(warp)));
  const RegionCase<D> rc = pillow_test::scattered_cells<D>(warp);
  const auto grid = std::make_shared<const StructuredGrid<D>>(rc.grid());
  const UniformRefinementZone<D> z = rc.zone();
  RefinementOptions without;
  without.placement.final_patches = false;
  const Mesh<D> before = two_refine(grid, z, without).mesh;
  Mesh<D> mesh = before;
  const double q0 = pillow_test::min_sj(before);
  REQUIRE(q0 > 0);
  REQUIRE(q0 < kPlacementPatchEnough);
  const int improved = place_worst_patches(mesh);
  const double q1 = pillow_test::min_sj(mesh);
  INFO("minimum ", q0, " -> ", q1, ", with centres ", pillow_test::min_verdict_sj(before), " -> ",
       pillow_test::min_verdict_sj(mesh), ", parametric ", pillow_test::min_parametric_sj(before), " -> ",
       pillow_test::min_parametric_sj(mesh), ", shortest edge ", pillow_test::shortest_edge(before), " -> ",
       pillow_test::shortest_edge(mesh), ", patches that rose: ", improved);
  CHECK(improved >= 1);
  CHECK(q1 >= q0 + kPlacementPatchGain);
  const std::string broken = pillow_test::placement_patch_violation(before, mesh);
  CHECK_MESSAGE(broken.empty(), broken);
  int moved = 0;
  for (NodeId n = 0; n < mesh.node_count(); ++n) moved += mesh.param(n) != before.param(n);
  CHECK(moved > 0);
  // two_refine runs the step after the final repair: the same mesh, and every claim and `pillowref check` pass.
  const check::CheckedRefinement<D> r = check::refine_and_check(grid, z, RefinementOptions{});
  CHECK_MESSAGE(r.ok(), (r.first_failure() ? r.first_failure()->first : std::string()));
  REQUIRE(r.result.mesh.node_count() == mesh.node_count());
  for (NodeId n = 0; n < mesh.node_count(); ++n) CHECK(r.result.mesh.param(n) == mesh.param(n));
}

}  // namespace

TEST_CASE("placement patches: the worst element as placed rises, under placement's rules") {
  check_step<3>(Warp::Uniform);
  check_step<3>(Warp::SphericalShell);
  check_step<2>(Warp::CylindricalShell);
}

TEST_CASE("placement patches: a mesh whose elements are all good enough is left as it is") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{4, 4});
  UniformRefinementZone<2> z(Index<2>{4, 4});
  z.set(5, true);
  RefinementOptions without;
  without.placement.final_patches = false;
  Mesh<2> mesh = two_refine(grid, z, without).mesh;  // one cell of a uniform grid: every corner at 0.5 or more
  REQUIRE(pillow_test::min_sj(mesh) >= kPlacementPatchEnough);
  const Mesh<2> before = mesh;
  CHECK(place_worst_patches(mesh) == 0);
  for (NodeId n = 0; n < mesh.node_count(); ++n) CHECK(mesh.param(n) == before.param(n));
}
