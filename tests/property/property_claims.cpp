// Property tests of every claim of the register (proofs/README.md, SPEC §4)
// over random structured regions, for every Alternative in 2D and 3D.
// Run longer or larger, or replay a failure: README, "Property tests".
#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>

#include "common/check/claims.hpp"
#include "common/kernel/memory_estimate.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {

template <int D>
void classify(const RegionCase<D>& region) {
  const auto t = pillow_test::traits(region);
  RC_CLASSIFY(t.concave, "concave");
  RC_CLASSIFY(t.touches_boundary, "touches boundary");
  RC_CLASSIFY(t.odd_offset, "odd offset");
  RC_CLASSIFY(t.odd_axis, "odd axis length");
  RC_TAG(pillow_test::to_string(region.warp));
}

/// Fail the property with the first violated claim. C5 is claimed with the
/// saddle repair on, on every grid (INTERPRETATIONS I13, I16); with it off a
/// C5 failure is tagged, so the printed mix shows how often it happens.
template <int D>
void assert_claims(const check::CheckedRefinement<D>& checked, bool positive_jacobians_claimed) {
  for (const check::Report& r : checked.reports) {
    if (!positive_jacobians_claimed && r.claim == check::Claim::PositiveJacobians) {
      RC_CLASSIFY(!r.ok, "C5 fails (not claimed here)");
      continue;
    }
    if (!r.ok)
      RC_FAIL(std::string(check::claim_name(r.claim)) + ": " + r.first + " (" + std::to_string(r.violations) +
              " violations)");
  }
}

/// Every claim (C5 claimed: saddle repair on) with the unremoved saddles
/// classified, and the memory estimate (memory_estimate.hpp), which rests on
/// an upper estimate of the elements made.
template <int D>
void every_claim_and_the_estimate(const check::CheckedRefinement<D>& checked, const StructuredGrid<D>& grid,
                                  const UniformRefinementZone<D>& zone, const RefinementOptions& opt) {
  int residual = 0;
  for (const PairRecord& p : checked.result.pairs) residual += p.residual_saddles;
  RC_CLASSIFY(residual > 0, "a saddle the repair could not remove");
  assert_claims(checked, true);
  const std::int64_t estimate = element_estimate(grid, zone, opt.refinement);
  if (estimate < checked.result.mesh.element_count())
    RC_FAIL("element_estimate " + std::to_string(estimate) + " is below the " +
            std::to_string(checked.result.mesh.element_count()) + " elements made");
}

/// C1–C6 with the default options and a drawn slice-pair offset.
template <int D>
void every_claim_holds(const RegionCase<D>& region, Alternative alt) {
  classify(region);
  RefinementOptions opt;
  opt.alternative = alt;
  opt.pair_offset = *rc::gen::inRange(0, 2).as("slice-pair offset");
  const auto grid = region.grid();
  every_claim_and_the_estimate(check::refine_and_check(grid, region.zone(), opt), grid, region.zone(), opt);
}

}  // namespace

RC_DOCTEST_PROP("property: 2D Alternative A: claims C1-C6", (const RegionCase<2>& r)) {
  every_claim_holds(r, Alternative::A);
}
RC_DOCTEST_PROP("property: 2D Alternative B: claims C1-C6", (const RegionCase<2>& r)) {
  every_claim_holds(r, Alternative::B);
}
RC_DOCTEST_PROP("property: 2D Alternative C: claims C1-C6", (const RegionCase<2>& r)) {
  every_claim_holds(r, Alternative::C);
}
RC_DOCTEST_PROP("property: 2D Alternative D: claims C1-C6", (const RegionCase<2>& r)) {
  every_claim_holds(r, Alternative::D);
}
RC_DOCTEST_PROP("property: 3D Alternative A: claims C1-C6", (const RegionCase<3>& r)) {
  every_claim_holds(r, Alternative::A);
}
RC_DOCTEST_PROP("property: 3D Alternative B: claims C1-C6", (const RegionCase<3>& r)) {
  every_claim_holds(r, Alternative::B);
}
RC_DOCTEST_PROP("property: 3D Alternative C: claims C1-C6", (const RegionCase<3>& r)) {
  every_claim_holds(r, Alternative::C);
}
RC_DOCTEST_PROP("property: 3D Alternative D: claims C1-C6", (const RegionCase<3>& r)) {
  every_claim_holds(r, Alternative::D);
}

namespace {
/// Pass axes: any non-empty subset of the D axes, in any order.
template <int D>
std::vector<int> drawn_pass_axes() {
  std::vector<int> axes(D);
  std::iota(axes.begin(), axes.end(), 0);
  const auto order = *rc::gen::container<std::vector<int>>(D, rc::gen::inRange(0, 1000)).as("pass-order keys");
  std::sort(axes.begin(), axes.end(),
            [&](int a, int b) { return order[a] < order[b] || (order[a] == order[b] && a < b); });
  axes.resize(static_cast<std::size_t>(*rc::gen::inRange(1, D + 1).as("number of passes")));
  return axes;
}

/// The other options: pass axes (any subset, any order), whole-cell shrink
/// sets, and saddle repair off (then C5 is not claimed and C3 asks only for
/// a manifold F, SPEC §3).
template <int D>
void options_keep_claims(const RegionCase<D>& region) {
  classify(region);
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  opt.axes = drawn_pass_axes<D>();
  opt.selection =
      *rc::gen::element(ShrinkSetSelection::Element, ShrinkSetSelection::WholeCell).as("shrink-set selection");
  opt.saddle_repair = *rc::gen::arbitrary<bool>().as("saddle repair");
  opt.pair_offset = *rc::gen::inRange(0, 2).as("slice-pair offset");
  RC_TAG(opt.saddle_repair ? "saddle repair on" : "saddle repair off");
  const auto grid = region.grid();
  assert_claims(check::refine_and_check(grid, region.zone(), opt), opt.saddle_repair);
}

/// C7: the same input refined twice gives the same mesh, bit for bit.
template <int D>
void deterministic(const RegionCase<D>& region) {
  classify(region);
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  const auto grid = region.grid();
  const auto zone = region.zone();
  const auto a = two_refine(grid, zone, opt);
  const auto b = two_refine(grid, zone, opt);
  const check::Report r = check::same_mesh(a.mesh, b.mesh);
  if (!r.ok) RC_FAIL(std::string(check::claim_name(r.claim)) + ": " + r.first);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D options (axes / whole-cell / saddle repair): claims C1-C6", (const RegionCase<2>& r)) {
  options_keep_claims(r);
}
RC_DOCTEST_PROP("property: 3D options (axes / whole-cell / saddle repair): claims C1-C6", (const RegionCase<3>& r)) {
  options_keep_claims(r);
}
RC_DOCTEST_PROP("property: 2D claim C7 (deterministic)", (const RegionCase<2>& r)) { deterministic(r); }
RC_DOCTEST_PROP("property: 3D claim C7 (deterministic)", (const RegionCase<3>& r)) { deterministic(r); }

namespace {
/// Three-refinement (INTERPRETATIONS I24): every claim, C4 with 3^passes per
/// selected cell and C7 (refined twice, bit for bit), under every
/// Alternative, any pass axes, element or whole-cell shrink sets.
template <int D>
void three_refinement_claims(const RegionCase<D>& region) {
  classify(region);
  RefinementOptions opt;
  opt.refinement = 3;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  RC_TAG(std::string("Alternative ") + to_char(opt.alternative));
  opt.axes = drawn_pass_axes<D>();
  opt.selection =
      *rc::gen::element(ShrinkSetSelection::Element, ShrinkSetSelection::WholeCell).as("shrink-set selection");
  const auto grid = region.grid();
  const auto checked = check::refine_and_check(grid, region.zone(), opt);
  every_claim_and_the_estimate(checked, grid, region.zone(), opt);
  const auto again = two_refine(grid, region.zone(), opt);
  const check::Report same = check::same_mesh(checked.result.mesh, again.mesh);
  if (!same.ok) RC_FAIL(std::string(check::claim_name(same.claim)) + ": " + same.first);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D three-refinement: claims C1-C7", (const RegionCase<2>& r)) {
  three_refinement_claims(r);
}
RC_DOCTEST_PROP("property: 3D three-refinement: claims C1-C7", (const RegionCase<3>& r)) {
  three_refinement_claims(r);
}
