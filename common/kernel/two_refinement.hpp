#pragma once
/// @file two_refinement.hpp
/// Two-refinement by pillowing: the passes X1, X2 (, X3) of thesis §2.2–2.3
/// with the Alternatives of §3.1 (SPEC §1). Each pass sweeps the slice pairs
/// of its axis from the origin; every processed pair's shrink set is selected
/// (shrink_set.hpp) and pillowed (pillow.hpp).

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alternative.hpp"
#include "element_marks.hpp"
#include "mesh.hpp"
#include "pillow.hpp"
#include "shrink_set.hpp"
#include "slice_pair.hpp"
#include "structured_grid.hpp"
#include "uniform_refinement_zone.hpp"

namespace pillow {

struct RefinementOptions {
  Alternative alternative = Alternative::D;  ///< the thesis's recommendation
  std::vector<int> axes;                     ///< 0-based pass axes in order; empty: 0, 1, ..., D-1
  int pair_offset = 0;                       ///< 0: pairs {0,1},{2,3},... from the origin; 1: {0},{1,2},...
  ShrinkSetSelection selection = ShrinkSetSelection::Element;
  bool saddle_repair = true;
  PlacementOptions placement;
};

/// One processed slice pair, as seen after its pillow.
struct PairRecord {
  int pass = 0;
  SlicePair pair;
  int shrink_set_size = 0;
  int surface_faces = 0;  ///< |F| = elements the pillow added
  int residual_saddles = 0;
};

struct PassRecord {
  int axis = 0;
  RefinementRule rule = RefinementRule::B;
  int pairs_processed = 0;
  int new_elements = 0;
};

/// Callbacks into the sweep, for the 2D step-by-step pictures and for the
/// pairing-rule check (check/pairing_rule.hpp). Either may be empty.
template <int D>
struct RefinementObserver {
  /// After S and F are selected, before the pillow: the mesh S was selected in.
  std::function<void(const Mesh<D>&, const ShrinkSet&, int pass, RefinementRule)> selected;
  /// After the pillow.
  std::function<void(const Mesh<D>&, const ShrinkSet&, const PairRecord&)> pillowed;
};

template <int D>
struct RefinementResult {
  Mesh<D> mesh;
  std::vector<PassRecord> passes;
  std::vector<PairRecord> pairs;
  std::vector<Repair> repairs;
  std::vector<char> ever_in_shrink_set;  ///< per original cell
  int invalid_after_placement = 0;       ///< elements left with a non-positive corner by placement
};

/// Validate options against the grid; throws std::invalid_argument with a one-line reason.
template <int D>
std::vector<int> pass_axes(const RefinementOptions& opt) {
  std::vector<int> axes = opt.axes;
  if (axes.empty())
    for (int d = 0; d < D; ++d) axes.push_back(d);
  std::vector<char> seen(D, 0);
  for (int a : axes) {
    if (a < 0 || a >= D) throw std::invalid_argument("pass axis " + std::to_string(a + 1) + " is not an axis of a " + std::to_string(D) + "D grid");
    if (seen[a]++) throw std::invalid_argument("pass axis " + std::to_string(a + 1) + " is given twice");
  }
  if (opt.pair_offset != 0 && opt.pair_offset != 1) throw std::invalid_argument("pair offset must be 0 or 1");
  return axes;
}

/// Two-refine `grid` on the zone `urz`.
/// @pre urz.extents() == grid.extents().
/// @post every Ω_URZ cell is covered by exactly 2^(number of passes) elements
///       (claim 4), the mesh is conformal (claim 2).
template <int D>
RefinementResult<D> two_refine(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                               const RefinementObserver<D>& observer = {}) {
  if (urz.extents() != grid.extents()) throw std::invalid_argument("selection and grid extents differ");
  const std::vector<int> axes = pass_axes<D>(opt);
  RefinementResult<D> out{Mesh<D>(grid), {}, {}, {}, {}, 0};
  Mesh<D>& mesh = out.mesh;
  out.ever_in_shrink_set.assign(static_cast<std::size_t>(grid.cell_count()), 0);
  const std::vector<std::int64_t> urz_cells = urz.cells();
  std::vector<std::int64_t> history_cells;  // cells holding elements in, or made by, a shrink set
  Marks marks;
  ShrinkSetOptions sopt;
  sopt.selection = opt.selection;
  sopt.congruence = uses_congruence(opt.alternative);
  sopt.saddle_repair = opt.saddle_repair;

  const int passes = static_cast<int>(axes.size());
  for (int pass = 0; pass < passes; ++pass) {
    const int d = axes[pass];
    const RefinementRule rule = rule_of_pass(opt.alternative, pass, passes);
    PassRecord prec{d, rule, 0, 0};
    const int extent = grid.extent(d);

    // Bucket candidate cells by pair; a pair is processed iff it holds an Ω_URZ cell.
    const std::vector<SlicePair> pairs = slice_pairs(d, extent, opt.pair_offset);
    std::vector<int> pair_of_layer(extent);
    for (int k = 0; k < static_cast<int>(pairs.size()); ++k)
      for (int l = 0; l < pairs[k].layers; ++l) pair_of_layer[pairs[k].first_layer + l] = k;
    std::vector<std::vector<std::int64_t>> candidates(pairs.size());
    std::vector<char> processed(pairs.size(), 0);
    for (std::int64_t c : urz_cells) {
      const int k = pair_of_layer[grid.cell_index(c)[d]];
      candidates[k].push_back(c);
      processed[k] = 1;
    }
    if (rule == RefinementRule::C)
      for (std::int64_t c : history_cells)
        if (!urz.contains(c)) candidates[pair_of_layer[grid.cell_index(c)[d]]].push_back(c);

    std::vector<std::int64_t> new_history;
    for (int k = 0; k < static_cast<int>(pairs.size()); ++k) {
      if (!processed[k]) continue;
      ShrinkSet s = select_shrink_set(mesh, urz, pairs[k], candidates[k], pass, rule, sopt, marks);
      marks.clear();
      for (ElementId e : s.elements) {
        const std::int64_t c = mesh.info(e).cell;
        if (!out.ever_in_shrink_set[static_cast<std::size_t>(c)]) {
          out.ever_in_shrink_set[static_cast<std::size_t>(c)] = 1;
          new_history.push_back(c);
        }
      }
      if (observer.selected) observer.selected(mesh, s, pass, rule);
      const PillowResult pr = pillow(mesh, s, pass, opt.placement);
      out.invalid_after_placement += pr.invalid_elements;
      PairRecord rec{pass, pairs[k], static_cast<int>(s.elements.size()), static_cast<int>(s.surface.size()), s.residual_saddles};
      out.pairs.push_back(rec);
      out.repairs.insert(out.repairs.end(), s.repairs.begin(), s.repairs.end());
      ++prec.pairs_processed;
      prec.new_elements += rec.surface_faces;
      if (observer.pillowed) observer.pillowed(mesh, s, rec);
    }
    history_cells.insert(history_cells.end(), new_history.begin(), new_history.end());
    out.passes.push_back(prec);
  }
  return out;
}

}  // namespace pillow
