#pragma once
/// @file nested_levels.hpp
/// Nested multi-level two-refinement (README "Nested levels"; INTERPRETATIONS
/// I26). The thesis refines one level (Ch. 1 contrasts it with octree
/// methods that reach 2^l per direction only after refining everything);
/// nesting applies the same passes again inside a level's Ω_URZ:
///
///  1. level_grid(): after level l, the 2^D uniform elements of every Ω_URZ
///     cell are, topologically, the cells of a structured grid twice as fine
///     (each cell's elements form a 2 x ... x 2 block in the grid's axes,
///     mesh.hpp). That grid, with the level's node positions inside the zone
///     and the coarse grid's map elsewhere, is level l+1's StructuredGrid.
///  2. nesting_violation(): level l+1's region must keep `margin` fine cells
///     from every fine cell outside level l's Ω_URZ, so that its transition
///     zone, and every node it moves, lies inside level l's uniform elements.
///  3. compose_levels(): the final mesh keeps level l's elements outside its
///     Ω_URZ and level l+1's elements inside it, merged on the zone's
///     boundary nodes, which level l+1 does not move (checked: a violation
///     is a std::logic_error naming the cell).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "alternative.hpp"
#include "mesh.hpp"
#include "structured_grid.hpp"
#include "uniform_refinement_zone.hpp"

namespace pillow {

/// Fine cells a nested region keeps from the outside of the coarser level's
/// Ω_URZ (Chebyshev distance, in fine cells): the farthest a transition zone
/// was seen to reach from its region, plus one cell so that no node on the
/// coarser zone's boundary is in a pillow. Measured over random regions
/// (tests/kernel/test_nested_levels.cpp; INTERPRETATIONS I26): 1 in 2D and 2
/// in 3D under Alternatives A and B, 1 in 2D and 3 in 3D under D, 2 and 4
/// under C, whose rule C in every pass lets the shrink sets grow along each
/// axis; the margin is D + 1 (D + 2 under C), tight in 3D under C and D.
/// compose_levels() checks the result all the same.
template <int D>
constexpr int nesting_margin(Alternative alt) {
  return alt == Alternative::C ? D + 2 : D + 1;
}

/// Level l+1's structured grid inside level l's Ω_URZ.
template <int D>
struct LevelGrid {
  std::shared_ptr<const StructuredGrid<D>> grid;  ///< 2 N_d cells per axis
  /// Per node of `grid`: the node of level l's mesh it is, or -1 for a node
  /// outside the closure of level l's Ω_URZ (placed by the coarse map).
  std::vector<NodeId> coarse_node;
};

/// The uniform elements of a two-refined Ω_URZ as the cells of a grid twice
/// as fine.
/// @param mesh  level l's mesh (smoothed or not); its physical positions become the fine grid's nodes.
/// @param urz   level l's Ω_URZ, each cell holding 2^D elements (claim C4).
/// @throws std::logic_error when an Ω_URZ cell's elements are not a 2^D block.
/// @post the fine grid's node (2c + s + corner bits) is the corner of the element of cell c in sub-cell s.
template <int D>
LevelGrid<D> level_grid(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz);

/// Whether the passes changed cell `cell`: it holds more than one element, or was in a shrink set
/// (RefinementResult::ever_in_shrink_set). The one definition composing, the summary and C4 across levels use.
template <int D>
bool touched_cell(const Mesh<D>& mesh, const std::vector<char>& ever_in_shrink_set, std::int64_t cell) {
  return ever_in_shrink_set[static_cast<std::size_t>(cell)] || mesh.elements_of_cell(cell).size() > 1;
}

/// The children of Ω_URZ's cells, in the fine grid (extents ×2).
template <int D>
UniformRefinementZone<D> children(const UniformRefinementZone<D>& urz);

/// Whether fine cell `c` keeps `margin` fine cells (Chebyshev distance) from every fine cell outside
/// children(coarse): the nesting condition for one cell.
template <int D>
bool nests(const UniformRefinementZone<D>& coarse, const Index<D>& c, int margin);

/// The first cell of `fine` (a region of level l+1, in fine cells) closer than
/// `margin` fine cells (Chebyshev distance) to a fine cell outside
/// children(coarse) (the domain's boundary is no such cell: the passes
/// treat it at every level as at the first); nullopt when the nesting
/// condition holds.
/// @pre fine.extents() == 2 coarse.extents().
template <int D>
std::optional<Index<D>> nesting_violation(const UniformRefinementZone<D>& coarse, const UniformRefinementZone<D>& fine,
                                          int margin);

/// One level of a nested refinement, as compose_levels() needs it.
template <int D>
struct LevelInput {
  const Mesh<D>* mesh = nullptr;                      ///< the level's refinement
  const UniformRefinementZone<D>* urz = nullptr;      ///< its region, in its grid's cells
  const std::vector<char>* ever_in_shrink_set = nullptr;  ///< per cell of its grid
  const std::vector<NodeId>* coarse_node = nullptr;   ///< LevelGrid::coarse_node into the previous level; null for level 1
};

/// The nested levels' final mesh.
template <int D>
struct LeveledMesh {
  std::vector<Point<D>> points;
  std::vector<std::array<NodeId, Cube<D>::corners>> elements;  ///< internal corner order
  /// Per element: the level that made or reshaped it (0: an untouched original cell).
  std::vector<int> level;
  std::vector<std::int64_t> original_cell;  ///< cell of level 1's grid it lies in
  std::vector<std::int64_t> level_cell;     ///< cell of its level's grid (level 1's grid for level 0)
  std::vector<int> created_pass;            ///< the pass of its level that created it (0: none)
};

/// Compose levels 1..L (in order) into one conformal mesh.
/// @throws std::logic_error when level l+1 changed an element outside level l's Ω_URZ, or moved a node of its
///         boundary (the nesting condition was not met).
template <int D>
LeveledMesh<D> compose_levels(const std::vector<LevelInput<D>>& levels);

extern template LevelGrid<2> level_grid<2>(const Mesh<2>&, const UniformRefinementZone<2>&);
extern template LevelGrid<3> level_grid<3>(const Mesh<3>&, const UniformRefinementZone<3>&);
extern template bool nests<2>(const UniformRefinementZone<2>&, const Index<2>&, int);
extern template bool nests<3>(const UniformRefinementZone<3>&, const Index<3>&, int);
extern template UniformRefinementZone<2> children<2>(const UniformRefinementZone<2>&);
extern template UniformRefinementZone<3> children<3>(const UniformRefinementZone<3>&);
extern template std::optional<Index<2>> nesting_violation<2>(const UniformRefinementZone<2>&,
                                                             const UniformRefinementZone<2>&, int);
extern template std::optional<Index<3>> nesting_violation<3>(const UniformRefinementZone<3>&,
                                                             const UniformRefinementZone<3>&, int);
extern template LeveledMesh<2> compose_levels<2>(const std::vector<LevelInput<2>>&);
extern template LeveledMesh<3> compose_levels<3>(const std::vector<LevelInput<3>>&);

}  // namespace pillow
