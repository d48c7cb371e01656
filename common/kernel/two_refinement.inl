#pragma once
/// @file two_refinement.inl
/// Bodies of two_refinement.hpp: the passes X1, X2 (, X3).

#include "two_refinement.hpp"

#include "pillow.hpp"
#include "placement_patch.hpp"

namespace pillow {

template <int D>
std::vector<int> pass_axes(const RefinementOptions& opt) {
  std::vector<int> axes = opt.axes;
  if (axes.empty())
    for (int d = 0; d < D; ++d) axes.push_back(d);
  std::vector<char> seen(D, 0);
  for (int a : axes) {
    if (a < 0 || a >= D)
      throw std::invalid_argument("pass axis " + std::to_string(a + 1) + " is not an axis of a " + std::to_string(D) +
                                  "D grid");
    if (seen[a]++) throw std::invalid_argument("pass axis " + std::to_string(a + 1) + " is given twice");
  }
  if (opt.pair_offset != 0 && opt.pair_offset != 1) throw std::invalid_argument("pair offset must be 0 or 1");
  if (opt.refinement != 2 && opt.refinement != 3)
    throw std::invalid_argument("refinement " + std::to_string(opt.refinement) + ": expected 2 or 3");
  if (opt.refinement == 3 && opt.pair_offset != 0)
    throw std::invalid_argument("a pair offset applies to two-refinement's slice pairs; three-refinement pillows every "
                                "layer alone");
  return axes;
}

template <int D>
RefinementResult<D> two_refine(std::shared_ptr<const StructuredGrid<D>> shared_grid,
                               const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                               const RefinementObserver<D>& observer, const std::optional<CellWindow<D>>& window) {
  const StructuredGrid<D>& grid = *shared_grid;
  if (urz.extents() != grid.extents()) throw std::invalid_argument("selection and grid extents differ");
  const std::vector<int> axes = pass_axes<D>(opt);
  const CellWindow<D> cells = window ? *window : CellWindow<D>::whole(grid.extents());
  const std::vector<std::int64_t> urz_cells = urz.cells();
  for (std::int64_t c : urz_cells)
    if (!cells.contains(grid.cell_index(c))) throw std::invalid_argument("a selected cell lies beyond the window");
  RefinementResult<D> out{Mesh<D>(shared_grid, cells), {}, {}, {}, {}, 0, opt.refinement};
  const int width = opt.refinement == 3 ? 1 : 2;  // three-refinement: one-layer pairs
  PlacementOptions placement = opt.placement;
  if (opt.refinement == 3) placement.rho = opt.placement.rho * 2 / 3;
  Mesh<D>& mesh = out.mesh;
  out.ever_in_shrink_set.assign(static_cast<std::size_t>(grid.cell_count()), 0);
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
    const std::vector<SlicePair> pairs = slice_pairs(d, extent, opt.pair_offset, width);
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
      const PillowResult pr = pillow(mesh, s, pass, placement);
      out.invalid_after_placement += pr.invalid_elements;
      PairRecord rec{pass, pairs[k], static_cast<int>(s.elements.size()), static_cast<int>(s.surface.size()),
                     s.residual_saddles};
      out.pairs.push_back(rec);
      out.repairs.insert(out.repairs.end(), s.repairs.begin(), s.repairs.end());
      ++prec.pairs_processed;
      prec.new_elements += rec.surface_faces;
      if (observer.pillowed) observer.pillowed(mesh, s, rec);
    }
    history_cells.insert(history_cells.end(), new_history.begin(), new_history.end());
    out.passes.push_back(prec);
  }
  // Step 5 of node placement: the elements the pillows' own repairs left low.
  if (placement.final_repair) repair_low_elements<D>(mesh, placement);
  // Step 6: the worst elements' patches, their created nodes moved together.
  if (placement.final_repair && placement.final_patches) place_worst_patches<D>(mesh);
  mesh.shrink_to_fit();  // the checks that follow allocate theirs in what the arrays' doubling left spare
  return out;
}

}  // namespace pillow
