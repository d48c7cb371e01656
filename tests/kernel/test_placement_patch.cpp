// kernel/placement_patch.hpp: step 6 of node placement lifts the worst element of a refinement under placement's
// rules (grid nodes fixed, every other node in its parametric cell and on its grid planes, no edge shorter than
// before, no minimum lower, centroids in their cells), on a uniform grid and a spherical shell sector, and a 2D
// cylindrical shell; two_refine runs it after the final repair. The objective's analytic gradient matches central
// differences.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "common/check/claims.hpp"
#include "common/kernel/placement_patch.hpp"
#include "common/kernel/placement_patch.inl"  // detail::PlacementPatchProblem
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

/// The patch problem's gradient (PlacementPatchProblem::gradient) against central differences of its objective
/// (what the descent minimises: node_sum over the patch's moving nodes, element_sum over its elements), at a
/// random point near the start of the worst element's patch, where some barriers are active.
template <int D>
void check_gradient(Warp warp) {
  CAPTURE(D);
  CAPTURE(std::string(pillow_test::to_string(warp)));
  const RegionCase<D> rc = pillow_test::scattered_cells<D>(warp);
  const auto grid = std::make_shared<const StructuredGrid<D>>(rc.grid());
  RefinementOptions without;
  without.placement.final_patches = false;
  Mesh<D> mesh = two_refine(grid, rc.zone(), without).mesh;
  detail::PlacementPatchProblem<D> p(mesh);
  ElementId worst = 0;
  for (ElementId e = 1; e < p.element_count(); ++e)
    if (p.quality(e) < p.quality(worst)) worst = e;
  std::vector<char> seen(static_cast<std::size_t>(p.node_count()), 0);
  const std::vector<std::int32_t> nodes = detail::worst_patch_nodes(p, worst, kPlacementPatchRings, seen);
  std::vector<PatchVariable> vars;
  std::vector<ElementId> elements;
  for (std::int32_t n : nodes) {
    const std::size_t before = vars.size();
    p.add_variables(n, vars);
    if (vars.size() > before)
      for (ElementId e : p.elements_of(n))
        if (std::find(elements.begin(), elements.end(), e) == elements.end()) elements.push_back(e);
  }
  REQUIRE(vars.size() >= 2);
  p.begin(elements, worst);
  auto put = [&](const Eigen::VectorXd& z) {
    for (std::size_t v = 0; v < vars.size(); ++v)
      p.coordinate(vars[v]) = vars[v].origin + vars[v].scale * z[static_cast<Eigen::Index>(v)];
    for (std::int32_t n : nodes) p.moved(n);
  };
  auto f = [&](const Eigen::VectorXd& z) {
    put(z);
    double sum = 0, low = 0;
    for (std::int32_t n : nodes) sum += p.node_sum(n, true);
    for (std::size_t i = 0; i < elements.size(); ++i) sum += p.element_sum(elements[i], i, low, true);
    return sum;
  };
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> step(-1, 1);
  Eigen::VectorXd z(static_cast<Eigen::Index>(vars.size()));
  double reach = 0.02;  // in units of each variable's scale; halved until the objective is finite
  do {
    for (Eigen::Index v = 0; v < z.size(); ++v) z[v] = reach * step(rng);
    reach /= 2;
  } while (!std::isfinite(f(z)) && reach > 1e-6);
  REQUIRE(std::isfinite(f(z)));
  put(z);
  int active = 0;  // barriers with a slope here: the nodes' cell barriers and the edges'
  for (std::int32_t n : nodes) active += p.node_sum(n, true) > 0;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const CornerPoints<D> xe = p.corners(p.x, elements[i]);
    Cube<D>::for_each_edge([&](int j, int c, int k) {
      active += p.edge_ratio(xe, mesh.element(elements[i]), c, k) < p.start[i].b[static_cast<std::size_t>(j)];
    });
  }
  INFO("active barriers: ", active);
  CHECK(active > 0);
  Eigen::VectorXd g(z.size());
  p.gradient(vars, g);
  const double largest = g.cwiseAbs().maxCoeff();
  REQUIRE(largest > 0);
  for (Eigen::Index v = 0; v < z.size(); ++v) {
    constexpr double h = 1e-7;
    Eigen::VectorXd plus = z, minus = z;
    plus[v] += h;
    minus[v] -= h;
    const double fp = f(plus), fm = f(minus);
    if (!std::isfinite(fp) || !std::isfinite(fm)) continue;
    CAPTURE(v);
    CHECK(g[v] == doctest::Approx((fp - fm) / (2 * h)).epsilon(1e-4).scale(largest));
  }
}

}  // namespace

TEST_CASE("placement patches: the objective's gradient matches central differences") {
  check_gradient<3>(Warp::Uniform);
  check_gradient<3>(Warp::SphericalShell);
  check_gradient<2>(Warp::CylindricalShell);
}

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
