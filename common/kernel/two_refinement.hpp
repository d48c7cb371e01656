#pragma once
/// @file two_refinement.hpp
/// Two-refinement by pillowing: the passes X1, X2 (, X3) of thesis §2.2–2.3
/// with the Alternatives of §3.1 (SPEC §1). Each pass sweeps the slice pairs
/// of its axis from the origin; every processed pair's shrink set is selected
/// (shrink_set.hpp) and pillowed (pillow.hpp).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alternative.hpp"
#include "element_marks.hpp"
#include "mesh.hpp"
#include "placement_options.hpp"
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
  /// 2: two-refinement (each pass halves every Ω_URZ element along its axis,
  /// 2^D per selected cell); 3: three-refinement by sheet insertion (one-layer
  /// pairs, each pillowed on both faces normal to the pass axis: thirds, 3^D
  /// per selected cell; INTERPRETATIONS I24).
  int refinement = 2;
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
  int invalid_after_placement =
      0;  ///< elements placement left with a scaled corner (or hex centre) Jacobian below its margin (node_placement.hpp)
  int refinement = 2;  ///< 2 or 3: each pass cuts every Ω_URZ element into this many

};

/// Validate options against the grid; throws std::invalid_argument with a one-line reason.
template <int D>
std::vector<int> pass_axes(const RefinementOptions& opt);

/// True when the passes cover all D axes (each selected cell becomes 2^D, or
/// 3^D, elements), false for a refinement along fewer (`--axes 1`).
template <int D>
bool refines_every_axis(const RefinementOptions& opt) {
  std::vector<int> axes = pass_axes<D>(opt);
  std::sort(axes.begin(), axes.end());
  return std::unique(axes.begin(), axes.end()) - axes.begin() == D;
}

/// Two-refine `grid` on the zone `urz` (or three-refine it, when
/// opt.refinement is 3: the same passes over one-layer pairs).
/// @param grid    shared with the result: its mesh maps parameters through it.
/// @param window  the cells the mesh materialises (cell_window.hpp); none: the
///                whole grid. The passes sweep the grid's own slice pairs
///                either way. Whether a window held the refinement (no shrink
///                set came near a side of it inside the grid) is
///                window_held()'s to say (refinement_window.hpp).
/// @pre urz.extents() == grid->extents(); every Ω_URZ cell lies in the window.
/// @post every Ω_URZ cell is covered by exactly opt.refinement^(number of
///       passes) elements (claim 4), the mesh is conformal (claim 2).
template <int D>
RefinementResult<D> two_refine(std::shared_ptr<const StructuredGrid<D>> grid, const UniformRefinementZone<D>& urz,
                               const RefinementOptions& opt, const RefinementObserver<D>& observer = {},
                               const std::optional<CellWindow<D>>& window = std::nullopt);

/// The same on a copy of `grid`, which the result then owns.
template <int D>
RefinementResult<D> two_refine(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                               const RefinementOptions& opt, const RefinementObserver<D>& observer = {}) {
  return two_refine<D>(std::make_shared<const StructuredGrid<D>>(grid), urz, opt, observer);
}

extern template std::vector<int> pass_axes<2>(const RefinementOptions&);
extern template std::vector<int> pass_axes<3>(const RefinementOptions&);
extern template RefinementResult<2> two_refine<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                  const UniformRefinementZone<2>&, const RefinementOptions&,
                                                  const RefinementObserver<2>&, const std::optional<CellWindow<2>>&);
extern template RefinementResult<3> two_refine<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                  const UniformRefinementZone<3>&, const RefinementOptions&,
                                                  const RefinementObserver<3>&, const std::optional<CellWindow<3>>&);

}  // namespace pillow
