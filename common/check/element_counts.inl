#pragma once
/// @file element_counts.inl
/// Body of element_counts() (element_counts.hpp): claim C4.

#include "element_counts.hpp"

namespace pillow::check {

template <int D>
Report element_counts(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz) {
  Report rep;
  rep.claim = Claim::ElementCounts;
  const Mesh<D>& m = r.mesh;
  const auto& grid = m.grid();
  std::int64_t per_cell = 1;
  for (std::size_t p = 0; p < r.passes.size(); ++p) per_cell *= r.refinement;
  // The cells beyond a window (cell_window.hpp) are the grid's own, one element each, outside Ω_URZ
  // (two_refine()'s precondition) and never in a shrink set: the window's cells are the ones to count.
  const CellWindow<D>& w = m.window();
  for (std::int64_t local = 0; local < w.cell_count(); ++local) {
    const std::int64_t c = m.info(static_cast<ElementId>(local)).cell;  // original element `local` is its cell's
    const auto n = static_cast<std::int64_t>(m.elements_of_cell(c).size());
    if (urz.contains(c)) {
      if (n != per_cell)
        rep.fail(cell_name(grid, c) + " is in the uniform refinement zone and holds " + std::to_string(n) +
                 " elements, not " + std::to_string(per_cell));
    } else if (!r.ever_in_shrink_set[static_cast<std::size_t>(c)] && n != 1) {
      rep.fail(cell_name(grid, c) + " was never in a shrink set but holds " + std::to_string(n) + " elements");
    }
  }
  std::int64_t added = 0;
  for (const PairRecord& p : r.pairs) added += p.surface_faces;
  if (m.element_count() != w.cell_count() + added)
    rep.fail("the mesh has " + std::to_string(m.element_count()) + " elements, but the " +
             std::to_string(w.cell_count()) + " cells plus |F| of every pillow make " +
             std::to_string(w.cell_count() + added));
  return rep;
}

}  // namespace pillow::check
