#pragma once
/// @file nested_counts.hpp
/// Claim C4 across nested levels (kernel/nested_levels.hpp; INTERPRETATIONS
/// I26): in the final mesh, every cell of level l's region holds 2^D times
/// what each of its 2^D children holds, where a child that level l+1 left
/// untouched holds one element and a child in level l+1's region holds what
/// this rule gives it one level down. A cell selected at every level 1..L
/// thus holds 2^(D·L) elements; a cell with a child in level l+1's
/// transition zone has no fixed count and is left out.

#include <vector>

#include "../kernel/nested_levels.hpp"
#include "../kernel/uniform_refinement_zone.hpp"
#include "report.hpp"

namespace pillow::check {

/// @param mesh     the composed levels (compose_levels()).
/// @param zones    level l's region at index l-1, in its grid's cells (extents ×2 per level).
/// @param touched  per level l >= 2 (index l-1; index 0 unused): per cell of its grid, 1 when level l's
///                 passes changed it (more than one element, or in a shrink set).
/// @return Claim::NestedElementCounts; the first violation names the level and the cell.
template <int D>
Report nested_element_counts(const LeveledMesh<D>& mesh, const std::vector<const UniformRefinementZone<D>*>& zones,
                             const std::vector<const std::vector<char>*>& touched);

extern template Report nested_element_counts<2>(const LeveledMesh<2>&,
                                                const std::vector<const UniformRefinementZone<2>*>&,
                                                const std::vector<const std::vector<char>*>&);
extern template Report nested_element_counts<3>(const LeveledMesh<3>&,
                                                const std::vector<const UniformRefinementZone<3>*>&,
                                                const std::vector<const std::vector<char>*>&);

}  // namespace pillow::check
