// Property tests of two-refinement on a window of the grid
// (common/kernel/refinement_window.hpp, INTERPRETATIONS I31): a region drawn
// as the claims' properties draw it, set in a larger uniform grid, refined
// once on the whole grid and once on the first window that holds it; the two
// must be the same refinement, entry for entry and bit for bit; and smoothed,
// the same smoothing.
// Run longer or larger, or replay a failure: README, "Property tests".
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <sstream>

#include "common/kernel/refinement_window.hpp"
#include "common/smooth/smooth.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace window_properties {

/// The drawn region with unselected layers added on each side of each axis, as many as `layers` draws (none on
/// some: the region then touches the grid's boundary there).
template <int D>
RegionCase<D> padded(const RegionCase<D>& r, const rc::Gen<int>& layers) {
  Index<D> below{}, above{};
  RegionCase<D> out;
  for (int d = 0; d < D; ++d) {
    below[d] = *layers.as("unselected layers below");
    above[d] = *layers.as("unselected layers above");
    out.extents[d] = r.extents[d] + below[d] + above[d];
  }
  out.selected.assign(static_cast<std::size_t>(out.cell_count()), 0);
  for (std::int64_t c = 0; c < r.cell_count(); ++c) {
    Index<D> k = multi_index(r.extents, c);
    for (int d = 0; d < D; ++d) k[d] += below[d];
    out.selected[static_cast<std::size_t>(out.cell_id(k))] = r.selected[static_cast<std::size_t>(c)];
  }
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <int D>
std::string point_text(const Point<D>& p) {
  std::ostringstream o;
  o.precision(17);
  o << "(" << p.transpose() << ")";
  return o.str();
}

/// The first difference between the whole grid's refinement and a windowed one, or "".
template <int D>
std::string first_difference(const RefinementResult<D>& whole, const RefinementResult<D>& windowed) {
  const Mesh<D>& a = whole.mesh;
  const Mesh<D>& b = windowed.mesh;
  const WholeMesh<D> w = whole_mesh(b);
  if (static_cast<std::int64_t>(w.elements.size()) != a.element_count() ||
      static_cast<std::int64_t>(w.points.size()) != a.node_count())
    return std::to_string(a.element_count()) + " elements and " + std::to_string(a.node_count()) +
           " nodes on the whole grid, " + std::to_string(w.elements.size()) + " and " +
           std::to_string(w.points.size()) + " put back from the window";
  for (ElementId e = 0; e < a.element_count(); ++e) {
    const auto s = static_cast<std::size_t>(e);
    if (w.elements[s] != a.element(e)) return "element " + std::to_string(e) + "'s nodes differ";
    const ElementInfo &x = a.info(e), &y = w.infos[s];
    if (x.cell != y.cell || x.created_pass != y.created_pass || x.sheet_mask != y.sheet_mask ||
        x.shrink_pass != y.shrink_pass)
      return "element " + std::to_string(e) + "'s cell, pass or sheets differ";
  }
  for (NodeId n = 0; n < a.node_count(); ++n)
    for (int d = 0; d < D; ++d)
      if (!same_bits(a.x(n)[d], w.points[static_cast<std::size_t>(n)][d]))
        return "node " + std::to_string(n) + " at " + point_text<D>(a.x(n)) + " on the whole grid, " +
               point_text<D>(w.points[static_cast<std::size_t>(n)]) + " in the window";
  for (NodeId n = 0; n < b.node_count(); ++n) {
    const NodeId m = whole_node(b, n);
    for (int d = 0; d < D; ++d)
      if (!same_bits(a.param(m)[d], b.param(n)[d])) return "node " + std::to_string(m) + "'s parameters differ";
  }
  if (whole.ever_in_shrink_set != windowed.ever_in_shrink_set) return "the cells ever in a shrink set differ";
  if (whole.pairs.size() != windowed.pairs.size()) return "the processed pairs differ in number";
  for (std::size_t k = 0; k < whole.pairs.size(); ++k) {
    const PairRecord &p = whole.pairs[k], &q = windowed.pairs[k];
    if (p.pass != q.pass || !(p.pair == q.pair) || p.shrink_set_size != q.shrink_set_size ||
        p.surface_faces != q.surface_faces || p.residual_saddles != q.residual_saddles)
      return "processed pair " + std::to_string(k) + " differs";
  }
  if (whole.repairs.size() != windowed.repairs.size()) return "the repairs differ in number";
  for (std::size_t k = 0; k < whole.repairs.size(); ++k) {
    const Repair &p = whole.repairs[k], &q = windowed.repairs[k];
    if (p.kind != q.kind || p.pass != q.pass || p.first_layer != q.first_layer || p.nodes != q.nodes ||
        p.elements_added != q.elements_added)
      return "repair " + std::to_string(k) + " differs";
  }
  if (whole.invalid_after_placement != windowed.invalid_after_placement)
    return "the elements placement left invalid differ in number";
  return "";
}

template <int D>
void window_gives_the_whole_grids_refinement(const RegionCase<D>& drawn) {
  const RegionCase<D> region = padded(drawn, rc::gen::inRange(0, 7));
  const UniformRefinementZone<D> zone = region.zone();
  RC_PRE(!zone.empty());
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("Alternative");
  opt.refinement = *rc::gen::element(2, 3).as("refinement");
  if (opt.refinement == 2) opt.pair_offset = *rc::gen::inRange(0, 2).as("slice-pair offset");
  opt.saddle_repair = *rc::gen::element(true, false).as("saddle repair");
  opt.selection = *rc::gen::element(ShrinkSetSelection::Element, ShrinkSetSelection::WholeCell).as("shrink sets");
  if (*rc::gen::inRange(0, 4).as("passes on fewer or reordered axes (0: yes)") == 0) {
    opt.axes = *rc::gen::container<std::vector<int>>(*rc::gen::inRange(1, D + 1).as("passes"), rc::gen::inRange(0, D));
    std::sort(opt.axes.begin(), opt.axes.end());
    opt.axes.erase(std::unique(opt.axes.begin(), opt.axes.end()), opt.axes.end());
    if (*rc::gen::arbitrary<bool>().as("reverse the axes")) std::reverse(opt.axes.begin(), opt.axes.end());
  }
  const auto grid = std::make_shared<const StructuredGrid<D>>(region.extents);
  const RefinementResult<D> whole = two_refine<D>(grid, zone, opt);
  // The windows production tries (windows_to_try()), after tighter ones than it starts with (margins 0, 1, 2, 3, 5):
  // every window window_held() accepts must give the whole grid's refinement.
  std::vector<CellWindow<D>> windows;
  for (int margin : {0, 1, 2, 3, 5}) windows.push_back(window_around(zone, margin));
  for (const CellWindow<D>& w : windows_to_try(zone)) windows.push_back(w);
  windows.erase(std::unique(windows.begin(), windows.end()), windows.end());
  int held = 0;
  for (const CellWindow<D>& w : windows) {
    std::optional<RefinementResult<D>> attempt;
    try {
      attempt.emplace(two_refine<D>(grid, zone, opt, {}, w));
    } catch (const WindowTooSmall&) {
      if (w.is_whole(region.extents)) RC_FAIL("the whole grid is too small a window");
      continue;
    }
    const RefinementResult<D>& windowed = *attempt;
    if (!window_held(windowed)) {
      if (w.is_whole(region.extents)) RC_FAIL("the whole grid did not hold its own refinement");
      continue;
    }
    ++held;
    const std::string diff = first_difference(whole, windowed);
    if (!diff.empty()) {
      std::ostringstream o;
      o << "window";
      for (int d = 0; d < D; ++d) o << (d ? " x " : " ") << w.lo[d] << ".." << w.hi[d];
      RC_FAIL(o.str() + " of a " + std::to_string(region.cell_count()) + "-cell grid: " + diff);
    }
  }
  const std::string diff = first_difference(whole, two_refine_on_window<D>(grid, zone, opt));
  if (!diff.empty()) RC_FAIL("two_refine_on_window: " + diff);
  RC_CLASSIFY(windows.size() == 1, "the only window is the whole grid");
  RC_CLASSIFY(windows.size() > 1 && held == 1, "only the whole grid held");
  RC_CLASSIFY(held > 1, "a window smaller than the grid held");
}

/// The first difference between two smoothings' reports, or "".
std::string report_difference(const SmoothReport& a, const SmoothReport& b) {
  if (a.sweeps != b.sweeps || a.untangle_left != b.untangle_left) return "the sweeps or the untangled differ";
  if (a.movable_nodes != b.movable_nodes)
    return std::to_string(a.movable_nodes) + " movable nodes on the whole grid, " + std::to_string(b.movable_nodes) +
           " counted on the window";
  if (a.moved_nodes != b.moved_nodes) return "the moved nodes differ in number";
  if (!same_bits(a.min_scaled_jacobian_before, b.min_scaled_jacobian_before) ||
      !same_bits(a.min_scaled_jacobian_after, b.min_scaled_jacobian_after))
    return "the minimum scaled Jacobians differ";
  return "";
}

/// Smoothing on a window (smooth.hpp's smooths_on_window()): a region's refinement on the whole grid, smoothed,
/// against the same on each window that held (margins 3, 4 and 5, tighter than production's, and the first
/// window production tries), smoothed: wherever the smoothing held too (SmoothReport::window_held), the two must be the
/// same mesh and the same report, bit for bit. The region is drawn at a smaller size than the claims' (extents
/// up to about half theirs in 2D, 40 % in 3D), and each axis gets 0-2 unselected layers on one side and 0-2 or
/// 9 on the other: 9 so that production's window (8 cells a side) is often smaller than the grid, few so that
/// the grid stays small. The 3D property runs a quarter of RC_PARAMS' cases: each smooths up to five times,
/// most of it in the worst-patch step.
template <int D>
void smoothing_on_a_window_is_the_whole_grids() {
  const RegionCase<D> drawn = *rc::gen::resize(D == 2 ? 50 : 40, rc::gen::arbitrary<RegionCase<D>>()).as("region");
  RegionCase<D> region;
  Index<D> below{};
  for (int d = 0; d < D; ++d) {
    const bool wide_below = *rc::gen::arbitrary<bool>().as("the side that may get 9 layers is below");
    const int few = *rc::gen::inRange(0, 3).as("unselected layers, one side");
    const int many = *rc::gen::element(0, 1, 2, 9).as("unselected layers, the other side");
    below[d] = wide_below ? many : few;
    region.extents[d] = drawn.extents[d] + few + many;
  }
  region.selected.assign(static_cast<std::size_t>(region.cell_count()), 0);
  for (std::int64_t c = 0; c < drawn.cell_count(); ++c) {
    Index<D> k = multi_index(drawn.extents, c);
    for (int d = 0; d < D; ++d) k[d] += below[d];
    region.selected[static_cast<std::size_t>(region.cell_id(k))] = drawn.selected[static_cast<std::size_t>(c)];
  }
  const UniformRefinementZone<D> zone = region.zone();
  RC_PRE(!zone.empty());
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("Alternative");
  opt.refinement = *rc::gen::element(2, 3).as("refinement");
  SmoothOptions so;
  const int how = *rc::gen::inRange(0, 3).as("smoothing (0: optimize all, 1: optimize created, 2: laplace created)");
  so.method = how == 2 ? SmoothMethod::Laplace : SmoothMethod::Optimize;
  so.scope = how == 0 ? SmoothScope::All : SmoothScope::Created;
  so.threads = *rc::gen::inRange(1, 3).as("threads");
  RC_ASSERT(smooths_on_window(so));
  const auto grid = std::make_shared<const StructuredGrid<D>>(region.extents);
  RefinementResult<D> whole = two_refine<D>(grid, zone, opt);
  const SmoothReport whole_report = smooth(whole.mesh, so);
  std::vector<CellWindow<D>> windows{window_around(zone, 3), window_around(zone, 4), window_around(zone, 5),
                                     windows_to_try(zone).front()};
  windows.erase(std::unique(windows.begin(), windows.end()), windows.end());
  int compared = 0, refused = 0;
  for (const CellWindow<D>& w : windows) {
    if (w.is_whole(region.extents)) continue;
    std::optional<RefinementResult<D>> attempt;
    try {
      attempt.emplace(two_refine<D>(grid, zone, opt, {}, w));
    } catch (const WindowTooSmall&) {
      continue;
    }
    if (!window_held(*attempt)) continue;
    const SmoothReport report = smooth(attempt->mesh, so);
    if (!report.window_held) {
      ++refused;
      continue;
    }
    ++compared;
    std::string diff = first_difference(whole, *attempt);
    if (diff.empty()) diff = report_difference(whole_report, report);
    if (!diff.empty()) {
      std::ostringstream o;
      o << "smoothed on window";
      for (int d = 0; d < D; ++d) o << (d ? " x " : " ") << w.lo[d] << ".." << w.hi[d];
      RC_FAIL(o.str() + " of a " + std::to_string(region.cell_count()) + "-cell grid: " + diff);
    }
  }
  RC_CLASSIFY(compared > 0, "a smoothed window compared");
  RC_CLASSIFY(compared > 0 && !windows_to_try(zone).front().is_whole(region.extents),
              "production's window smaller than the grid");
  RC_CLASSIFY(refused > 0, "a smoothing reached a window side");
  RC_CLASSIFY(whole_report.moved_nodes > 0, "some node moved");
}

}  // namespace window_properties

RC_DOCTEST_PROP("property: 2D refinement on a window is the whole grid's", (const RegionCase<2>& r)) {
  window_properties::window_gives_the_whole_grids_refinement(r);
}
RC_DOCTEST_PROP("property: 3D refinement on a window is the whole grid's", (const RegionCase<3>& r)) {
  window_properties::window_gives_the_whole_grids_refinement(r);
}
RC_DOCTEST_PROP("property: 2D smoothing on a window is the whole grid's", ()) {
  window_properties::smoothing_on_a_window_is_the_whole_grids<2>();
}
RC_DOCTEST_PROP_SHARE("property: 3D smoothing on a window is the whole grid's", 4, ()) {
  window_properties::smoothing_on_a_window_is_the_whole_grids<3>();
}
