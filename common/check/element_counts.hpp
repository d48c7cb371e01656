#pragma once
/// @file element_counts.hpp
/// Claim C4 (thesis §2.2 "Note on number of hexes refined", Table 3-1;
/// SPEC §4): after k passes every Ω_URZ cell holds exactly 2^k elements
/// (8 for the three passes of a hex grid), cells that were never in a shrink
/// set hold their one original element, and each pillow adds exactly |F|
/// elements (checked per pillow by refine_and_check(), in total here).
/// Argument: proofs/counting.md.

#include <cstdint>
#include <string>

#include "../kernel/two_refinement.hpp"
#include "report.hpp"

namespace pillow::check {

/// @param r    a refinement of the grid r.mesh.grid() on the zone urz.
/// @return the first Ω_URZ cell with a wrong count, or the first untouched
///         cell that changed, or the first mismatch of the pillow arithmetic.
template <int D>
Report element_counts(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz) {
  Report rep;
  rep.claim = "C4-element-counts";
  const Mesh<D>& m = r.mesh;
  const auto& grid = m.grid();
  const std::int64_t per_cell = std::int64_t{1} << r.passes.size();
  for (std::int64_t c = 0; c < grid.cell_count(); ++c) {
    const auto n = static_cast<std::int64_t>(m.elements_of_cell(c).size());
    if (urz.contains(c)) {
      if (n != per_cell)
        rep.fail(cell_name(grid, c) + " is in the uniform refinement zone and holds " + std::to_string(n) + " elements, not " + std::to_string(per_cell));
    } else if (!r.ever_in_shrink_set[static_cast<std::size_t>(c)] && n != 1) {
      rep.fail(cell_name(grid, c) + " was never in a shrink set but holds " + std::to_string(n) + " elements");
    }
  }
  std::int64_t added = 0;
  for (const PairRecord& p : r.pairs) added += p.surface_faces;
  if (m.element_count() != grid.cell_count() + added)
    rep.fail("the mesh has " + std::to_string(m.element_count()) + " elements, but the " + std::to_string(grid.cell_count()) + " cells plus |F| of every pillow make " +
             std::to_string(grid.cell_count() + added));
  return rep;
}

}  // namespace pillow::check
