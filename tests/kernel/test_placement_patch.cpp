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
#include "support/region_case.hpp"

using namespace pillow;
using pillow_test::RegionCase;
using pillow_test::Warp;

namespace {

/// What the step may not lower, over a whole mesh.
template <int D>
struct Lows {
  double corner = std::numeric_limits<double>::infinity();      ///< physical scaled corner Jacobian
  double with_centre = std::numeric_limits<double>::infinity(); ///< the same with hex centres (Verdict's)
  double parametric = std::numeric_limits<double>::infinity();  ///< scaled corner Jacobian in parametric space
  double edge = std::numeric_limits<double>::infinity();        ///< shortest physical edge
};

template <int D>
Lows<D> lows(const Mesh<D>& mesh) {
  Lows<D> l;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> x = corner_points(mesh, e);
    CornerPoints<D> u;
    for (int c = 0; c < Cube<D>::corners; ++c) u[c] = mesh.param(mesh.element(e)[c]);
    l.corner = std::min(l.corner, scaled_jacobian<D>(x));
    l.with_centre = std::min(l.with_centre, scaled_jacobian<D>(x));
    if constexpr (D == 3) l.with_centre = std::min(l.with_centre, scaled_determinant<D>(centre_jacobian<D>(x)));
    l.parametric = std::min(l.parametric, scaled_jacobian<D>(u));
    Cube<D>::for_each_edge([&](int, int c, int k) { l.edge = std::min(l.edge, (x[k] - x[c]).norm()); });
  }
  return l;
}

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
  const Lows<D> l0 = lows(before);
  REQUIRE(l0.corner > 0);
  REQUIRE(l0.corner < kPlacementPatchEnough);
  const int improved = place_worst_patches(mesh);
  const Lows<D> l1 = lows(mesh);
  INFO("minimum ", l0.corner, " -> ", l1.corner, ", with centres ", l0.with_centre, " -> ", l1.with_centre,
       ", parametric ", l0.parametric, " -> ", l1.parametric, ", shortest edge ", l0.edge, " -> ", l1.edge,
       ", patches that rose: ", improved);
  CHECK(improved >= 1);
  CHECK(l1.corner >= l0.corner + kPlacementPatchGain);
  CHECK(l1.with_centre >= l0.with_centre);
  CHECK(l1.edge >= l0.edge);
  CHECK(l1.parametric >= std::min(l0.parametric, kParametricFloor));
  int moved = 0;
  const NodeId grid_nodes = static_cast<NodeId>(grid->node_count());
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    CAPTURE(n);
    const Point<D>& u0 = before.param(n);
    const Point<D>& u1 = mesh.param(n);
    if (n < grid_nodes) {
      CHECK(u1 == u0);
      continue;
    }
    for (int a = 0; a < D; ++a) {
      CHECK(std::floor(u1[a]) == std::floor(u0[a]));  // its parametric cell
      if (u0[a] == std::floor(u0[a])) CHECK(u1[a] == u0[a]);  // its grid planes
    }
    CHECK((mesh.x(n) - grid->map(u1)).norm() <= 1e-12);
    moved += u1 != u0;
  }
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
  REQUIRE(lows(mesh).corner >= kPlacementPatchEnough);
  const Mesh<2> before = mesh;
  CHECK(place_worst_patches(mesh) == 0);
  for (NodeId n = 0; n < mesh.node_count(); ++n) CHECK(mesh.param(n) == before.param(n));
}
