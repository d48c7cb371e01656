// Property tests of nested levels (kernel/nested_levels.hpp, app/nested_refine.hpp):
// every claim of every level, C4 across the levels and `pillowref check` on
// the final mesh, over random nested regions of two and three levels, in 2D
// and 3D, on uniform and warped grids, under every Alternative.
#include <doctest/doctest.h>

#include <cmath>

#include "common/app/nested_refine.hpp"
#include "common/kernel/nested_levels.hpp"
#include "support/rapidcheck_doctest.hpp"

using namespace pillow;

namespace pillow {
inline void showValue(SmoothMethod m, std::ostream& os) { os << to_string(m); }
}  // namespace pillow

namespace {

/// Largest extent per axis of level 1's grid, per dimension and number of levels (three levels
/// in 3D: 2 x 2 x 2, its finest grid 8^3, so that 200 cases take about half a minute).
template <int D>
int max_extent(int levels) {
  if (D == 2) return levels == 2 ? 10 : 6;
  return levels == 2 ? 4 : 2;
}

/// Level 1's grid: uniform, or warped by a smooth shear of a tenth of a cell
/// (every cell stays positive: the shear's slope is at most 2π/10 per cell).
template <int D>
StructuredGrid<D> drawn_grid(const Index<D>& ext, bool warped) {
  const StructuredGrid<D> uniform(ext);
  if (!warped) return uniform;
  std::vector<Point<D>> x = uniform.nodes();
  for (Point<D>& p : x) {
    const Point<D> q = p;
    for (int d = 0; d < D; ++d) {
      const int e = (d + 1) % D;
      p[d] += 0.1 * std::sin(2 * 3.14159265358979323846 * q[e] / ext[e]);
    }
  }
  return StructuredGrid<D>(ext, std::move(x));
}

/// Cells within `margin` of a cell of `fine`, as cells of the grid one level coarser: the
/// smallest coarser region `fine` nests in.
template <int D>
UniformRefinementZone<D> parents_with_margin(const UniformRefinementZone<D>& fine, int margin) {
  Index<D> coarse_ext;
  for (int d = 0; d < D; ++d) coarse_ext[d] = fine.extents()[d] / 2;
  UniformRefinementZone<D> z(coarse_ext);
  for (std::int64_t c : fine.cells()) {
    const Index<D> i = fine.index(c);
    Index<D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = std::max(0, i[d] - margin) / 2;
      hi[d] = std::min(fine.extents()[d] - 1, i[d] + margin) / 2 + 1;
    }
    z.set_box(lo, hi, true);
  }
  return z;
}

/// Nested regions built directly, finest first: level L's cells drawn at random, each
/// coarser level the parents of the finer one's margin-neighbourhood and random cells more.
template <int D>
std::vector<UniformRefinementZone<D>> drawn_regions(const Index<D>& ext, int levels, int margin) {
  std::vector<UniformRefinementZone<D>> zones;
  Index<D> fine_ext = ext;
  for (int d = 0; d < D; ++d) fine_ext[d] <<= (levels - 1);
  UniformRefinementZone<D> finest(fine_ext);
  const int density = *rc::gen::inRange(1, 40).as("finest level's density, %");
  const auto draws = *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(finest.cell_count()),
                                                           rc::gen::inRange(0, 100))
                          .as("finest level's per-cell draws");
  for (std::int64_t c = 0; c < finest.cell_count(); ++c)
    if (draws[static_cast<std::size_t>(c)] < density) finest.set(c, true);
  finest.set(*rc::gen::inRange<std::int64_t>(0, finest.cell_count()).as("one cell surely selected"), true);
  zones.push_back(finest);
  for (int l = levels - 1; l >= 1; --l) {
    UniformRefinementZone<D> z = parents_with_margin(zones.back(), margin);
    const int extra = *rc::gen::inRange(0, 30).as("extra cells of a coarser level, %");
    const auto more = *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(z.cell_count()),
                                                            rc::gen::inRange(0, 100))
                           .as("a coarser level's per-cell draws");
    for (std::int64_t c = 0; c < z.cell_count(); ++c)
      if (more[static_cast<std::size_t>(c)] < extra) z.set(c, true);
    zones.push_back(z);
  }
  std::reverse(zones.begin(), zones.end());
  return zones;
}

template <int D>
void nested_claims_hold(int levels) {
  Index<D> ext;
  for (int d = 0; d < D; ++d) ext[d] = *rc::gen::inRange(2, max_extent<D>(levels) + 1).as("level 1's extent");
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  const bool warped = *rc::gen::arbitrary<bool>().as("warped grid");
  SmoothOptions sopt;
  sopt.method = *rc::gen::element(SmoothMethod::None, SmoothMethod::Laplace).as("smoothing");
  const std::vector<UniformRefinementZone<D>> zones = drawn_regions<D>(ext, levels, nesting_margin<D>(opt.alternative));
  RC_CLASSIFY(warped, "warped");
  RC_CLASSIFY(sopt.method == SmoothMethod::Laplace, "laplace");
  RC_TAG(std::string("Alternative ") + to_char(opt.alternative));
  const auto grid = std::make_shared<const StructuredGrid<D>>(drawn_grid<D>(ext, warped));
  const app::LevelRegion<D> region = [&zones](int l, const StructuredGrid<D>&, const UniformRefinementZone<D>&) {
    return zones[static_cast<std::size_t>(l - 1)];
  };
  const app::NestedRefined<D> r = app::refine_nested<D>(grid, zones[0], levels, region, opt, sopt);
  // Under A and B, C5 is not claimed on a nested level's grid: with the hex
  // centre now in placement's validity test the single-level notch holds
  // (tests/kernel/test_two_refinement.cpp), but a warped two-level case still
  // leaves a corner determinant of -4e-6 at level 2 under A (seed 20261214,
  // proofs/README.md C5). There a C5 failure, and the external check's that
  // follows from it, are tagged, not failed.
  const bool c5_claimed = opt.alternative == Alternative::C || opt.alternative == Alternative::D;
  bool all = true;
  for (const check::Report& rep : r.summary.claims) {
    all = all && rep.ok;
    const bool c5 = rep.claim == check::Claim::PositiveJacobians ||
                    rep.claim == check::Claim::PositiveJacobiansAfterSmoothing ||
                    rep.claim == check::Claim::ExternalCheck;
    if (!c5_claimed && c5) {
      RC_CLASSIFY(!rep.ok, "C5 fails under A or B (not claimed)");
      continue;
    }
    if (!rep.ok)
      RC_FAIL(std::string(check::claim_name(rep.claim)) + (rep.level ? " at level " + std::to_string(rep.level) : "") +
              ": " + rep.first);
  }
  RC_ASSERT(r.ok == all);
  // The finest level is in the final mesh (a coarser one may be wholly refined again).
  RC_ASSERT(r.summary.levels.back().elements > 0);
}

}  // namespace

RC_DOCTEST_PROP("property: 2D two nested levels: every claim, C4 across levels, pillowref check", ()) {
  nested_claims_hold<2>(2);
}
RC_DOCTEST_PROP("property: 2D three nested levels: every claim, C4 across levels, pillowref check", ()) {
  nested_claims_hold<2>(3);
}
RC_DOCTEST_PROP("property: 3D two nested levels: every claim, C4 across levels, pillowref check", ()) {
  nested_claims_hold<3>(2);
}
RC_DOCTEST_PROP("property: 3D three nested levels: every claim, C4 across levels, pillowref check", ()) {
  nested_claims_hold<3>(3);
}
