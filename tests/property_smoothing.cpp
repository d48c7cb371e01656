// Property: after any smoother, on random regions of random grids (uniform,
// graded, warped; tests/support/region_generators.hpp), the mesh stays
// conformal, every corner Jacobian stays positive, boundary nodes stay on the
// boundary and the minimum scaled Jacobian does not go down (claim S1).
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "common/check/smoothing.hpp"
#include "common/smooth/smooth.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {
template <int D>
void smoothing_keeps_claims(const RegionCase<D>& region) {
  RC_TAG(pillow_test::to_string(region.warp));
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  SmoothOptions so;
  so.method = *rc::gen::element(SmoothMethod::Laplace, SmoothMethod::Optimize).as("smoother");
  so.scope = *rc::gen::element(SmoothScope::Created, SmoothScope::All).as("scope");
  so.objective = *rc::gen::element(SmoothObjective::MinScaledJacobian, SmoothObjective::InverseMeanRatio).as("objective");
  so.iterations = *rc::gen::inRange(1, 4).as("sweeps");  // the claims hold after every sweep
  RC_TAG(std::string(to_string(so.method)));
  const auto grid = region.grid();
  auto r = two_refine(grid, region.zone(), opt);
  const check::Report valid_before = check::positive_jacobians(r.mesh);  // C5, claimed with the default options
  if (!valid_before.ok) RC_FAIL("before smoothing: " + valid_before.claim + ": " + valid_before.first);
  const std::vector<Point<D>> before = r.mesh.points();
  const SmoothReport rep = smooth(r.mesh, so);
  RC_CLASSIFY(rep.moved_nodes > 0, "some node moved");
  for (const check::Report& c : {check::conformal(r.mesh), check::positive_jacobians(r.mesh), check::smoothing_preserved(before, r.mesh)})
    if (!c.ok) RC_FAIL(c.claim + ": " + c.first);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D smoothing keeps C2 C5 and S1", (const RegionCase<2>& r)) { smoothing_keeps_claims(r); }
RC_DOCTEST_PROP("property: 3D smoothing keeps C2 C5 and S1", (const RegionCase<3>& r)) { smoothing_keeps_claims(r); }
