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
Report element_counts(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz);

extern template Report element_counts<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz);
extern template Report element_counts<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz);

}  // namespace pillow::check
