#pragma once
/// @file nested_refine.hpp
/// Nested multi-level two-refinement on the command line (`refine --level
/// L:SPEC`, `adapt`; README "Nested levels"): each level refined and every
/// claim checked on it, the levels composed (kernel/nested_levels.hpp), the
/// final mesh checked as `pillowref check` would, and a summary per level.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../check/claims.hpp"
#include "../io/mesh_arrays.hpp"
#include "../kernel/nested_levels.hpp"
#include "../kernel/two_refinement.hpp"
#include "../smooth/smooth_options.hpp"
#include "summary.hpp"

namespace pillow::app {

/// One `--level L:SPEC`: a selection spec (selection_spec.hpp) adding cells to level L's region.
struct LevelSpec {
  int level = 2;
  std::string spec;
};

/// Parse the `--level` arguments.
/// @throws std::invalid_argument naming the argument: no `L:`, L below 2, or a level skipped
///         (level 3 without level 2).
std::vector<LevelSpec> parse_level_specs(const std::vector<std::string>& args);

/// Level l's region (l >= 2) on its grid, given level l-1's region on the grid one level coarser.
template <int D>
using LevelRegion =
    std::function<UniformRefinementZone<D>(int level, const StructuredGrid<D>& grid, const UniformRefinementZone<D>& coarser)>;

/// A nested refinement with every claim checked on every level.
template <int D>
struct NestedRefined {
  std::vector<check::CheckedRefinement<D>> levels;  ///< level l at index l-1 (its mesh smoothed when asked)
  std::vector<UniformRefinementZone<D>> zones;      ///< level l's region, in its grid's cells
  std::vector<std::vector<NodeId>> coarse_nodes;    ///< level l >= 2: LevelGrid::coarse_node
  std::vector<std::vector<char>> touched;           ///< per level: cells its passes changed
  LeveledMesh<D> mesh;                               ///< the final mesh
  Summary summary;
  io::CellFields fields;  ///< original_cell, in_urz (level 1's), level, created_pass, scaled_jacobian
  bool ok = false;        ///< every claim of every level, the nested counts and the external check hold
  const check::Report* failed_external_check() const;
};

/// What nested levels need before any region is known: every level's whole grid is materialised
/// (its cells' elements, the next level's grid), level l's grid having 2^(l-1) N_d cells per axis.
/// @return bytes: the base, and per cell of every level's grid kBytesPerGridCell plus the level
///         grid's own arrays (a lower estimate: the regions' elements come on top).
/// @throws std::invalid_argument naming the level whose grid would have more than kMaxNodes nodes.
template <int D>
std::uint64_t nested_memory_floor(const Index<D>& extents, int levels);

/// Refine `levels` nested levels.
/// @param zone1   level 1's region on `grid`.
/// @param region  level l's region for l = 2..levels.
/// @param sopt    smoothing of level 1; levels 2.. smooth their created nodes only (the nodes
///                they share with the coarser level stay where it put them).
/// @param external  also run `pillowref check` on the final mesh (what `refine` writes is always
///                  checked; the exhaustive proof samples it).
/// @throws std::invalid_argument for a region that breaks the nesting condition (naming the level and
///         its first offending cell), an empty region, or three-refinement.
template <int D>
NestedRefined<D> refine_nested(std::shared_ptr<const StructuredGrid<D>> grid, const UniformRefinementZone<D>& zone1,
                               int levels, const LevelRegion<D>& region, const RefinementOptions& opt,
                               const SmoothOptions& sopt, bool external = true);

extern template std::uint64_t nested_memory_floor<2>(const Index<2>&, int);
extern template std::uint64_t nested_memory_floor<3>(const Index<3>&, int);
extern template NestedRefined<2> refine_nested<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                  const UniformRefinementZone<2>&, int, const LevelRegion<2>&,
                                                  const RefinementOptions&, const SmoothOptions&, bool);
extern template NestedRefined<3> refine_nested<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                  const UniformRefinementZone<3>&, int, const LevelRegion<3>&,
                                                  const RefinementOptions&, const SmoothOptions&, bool);

}  // namespace pillow::app
