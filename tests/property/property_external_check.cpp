// Property: `pillowref check`'s library (check/external/) passes every mesh
// the refinement makes, as placed or smoothed, on random regions of random
// grids (uniform, graded, warped): the geometric checks agree with the
// refinement's own claims (C1, C2, C4, C5, C6 and S1), without its
// bookkeeping.
#include <doctest/doctest.h>

#include "common/check/external/check_refinement.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {
template <int D>
void external_check_passes(const RegionCase<D>& region) {
  RC_TAG(pillow_test::to_string(region.warp));
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  SmoothOptions so;
  so.method = *rc::gen::element(SmoothMethod::None, SmoothMethod::Laplace, SmoothMethod::Optimize).as("smoother");
  so.scope = *rc::gen::element(SmoothScope::Created, SmoothScope::All).as("scope");
  so.iterations = *rc::gen::inRange(1, 6).as("sweeps");
  RC_TAG(std::string(to_string(so.method)));
  const auto grid = region.grid();
  const auto zone = region.zone();
  auto r = two_refine(grid, zone, opt);
  if (so.method != SmoothMethod::None) smooth(r.mesh, so);
  const check::MeshCheckReport rep = check::check_refinement(r.mesh, zone);
  if (!rep.ok())
    RC_FAIL(std::string(check::violation_name(rep.violations.front().kind)) + ": " + rep.violations.front().message +
            " (" + std::to_string(rep.violations.size()) + " violations)");
  RC_ASSERT(rep.selected_cells > 0);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D pillowref check passes every refinement", (const RegionCase<2>& r)) {
  external_check_passes(r);
}
RC_DOCTEST_PROP("property: 3D pillowref check passes every refinement", (const RegionCase<3>& r)) {
  external_check_passes(r);
}
