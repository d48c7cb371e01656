#pragma once
/// @file refinement_window.hpp
/// Two-refinement on a window of the grid (cell_window.hpp): the mesh holds
/// only a box of cells around Ω_URZ, and the cells beyond it stay implicit,
/// the grid itself (issue 15: work proportional to the region). The thesis
/// refines the whole grid (§2.2); a window gives the same mesh, element for
/// element and bit for bit, when every shrink set keeps clear of the window's
/// sides inside the grid, because every step of the sweep looks at most two
/// cells beyond a shrink set (shrink_set.hpp's repairs, node placement's cell
/// neighbourhoods and patches) and moves only the nodes the pillows create
/// (INTERPRETATIONS I31). window_held() says whether a refinement kept clear;
/// one that did not is run again on a larger window, up to the whole grid.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cell_window.hpp"
#include "two_refinement.hpp"

namespace pillow {

/// Cells every shrink set keeps between itself and a window side that lies
/// inside the grid: the two cells the sweep looks beyond a shrink set, and one
/// more.
inline constexpr int kWindowClearance = 3;
/// The first window's margin around Ω_URZ's bounding box, in cells per side.
inline constexpr int kFirstWindowMargin = 8;

/// What a refinement materialises: every cell of the grid (the thesis's
/// way), or a window around Ω_URZ where it gives the same refinement: on a
/// uniform grid with a cell selected (kernel/refinement_window.hpp; on a grid
/// with node coordinates a far cell's quality can steer the placement's patch
/// step, so the whole grid is refined there).
enum class Materialise { WholeGrid, Window };

/// True when `how` asks for a window and one gives the whole grid's refinement of `urz` on `grid`.
template <int D>
bool refines_on_window(Materialise how, const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz) {
  return how == Materialise::Window && grid.uniform() && !urz.empty();
}

/// Ω_URZ's bounding box grown by `margin` cells per side, clamped to the grid.
/// @pre urz is not empty; margin >= 0.
template <int D>
CellWindow<D> window_around(const UniformRefinementZone<D>& urz, int margin);

/// The windows a windowed refinement tries, in order: margins
/// kFirstWindowMargin, twice that, and so on, each a strictly larger box,
/// ending with the whole grid.
/// @pre urz is not empty.
template <int D>
std::vector<CellWindow<D>> windows_to_try(const UniformRefinementZone<D>& urz);

/// True when the refinement's mesh is the whole grid, or when no cell that
/// was ever in a shrink set lies within kWindowClearance cells of a side of
/// the mesh's window that is not a side of the grid.
template <int D>
bool window_held(const RefinementResult<D>& r);

/// Called before a refinement on a window starts (it may throw to refuse
/// it: `refine`'s memory limit for that window).
template <int D>
using BeforeWindow = std::function<void(const CellWindow<D>&)>;

/// Two-refine on each of windows_to_try(urz) in turn, and return the first
/// refinement its window held (window_held(); one that throws WindowTooSmall
/// did not). The last window is the whole grid, so this always returns.
/// @param observer  called on every attempt's sweep (a caller gathering from
///                  it starts afresh at each `attempt(k)`), or empty.
/// @param before    called with each attempt's window before it starts, or empty.
/// @pre urz is not empty.
template <int D>
RefinementResult<D> two_refine_on_window(std::shared_ptr<const StructuredGrid<D>> grid,
                                         const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                         const std::function<RefinementObserver<D>(int attempt)>& observer = {},
                                         const BeforeWindow<D>& before = {});

/// The id element e of a windowed mesh has in the same refinement of the
/// whole grid: an original element's is its cell's id, a created element's
/// is the grid's cell count plus its place among the created ones.
template <int D>
ElementId whole_element(const Mesh<D>& m, ElementId e);

/// The id node n of a windowed mesh has in the same refinement of the whole
/// grid: a grid node's is its grid id, a created node's the grid's node count
/// plus its place among the created ones.
template <int D>
NodeId whole_node(const Mesh<D>& m, NodeId n);

/// A windowed refinement with the cells beyond its window put back: the
/// arrays the whole grid's refinement has (what a writer needs).
template <int D>
struct WholeMesh {
  std::vector<Point<D>> points;                     ///< physical, by whole_node() id
  std::vector<typename Mesh<D>::Corners> elements;  ///< by whole_element() id, nodes by whole_node() id
  std::vector<ElementInfo> infos;                   ///< by whole_element() id
};

/// The whole grid's arrays of a windowed refinement's mesh: O(grid cells).
/// @post equal, entry for entry, to the arrays of the whole grid's mesh when
///       the refinement is the same (window_held()).
template <int D>
WholeMesh<D> whole_mesh(const Mesh<D>& m);

extern template CellWindow<2> window_around<2>(const UniformRefinementZone<2>&, int);
extern template CellWindow<3> window_around<3>(const UniformRefinementZone<3>&, int);
extern template std::vector<CellWindow<2>> windows_to_try<2>(const UniformRefinementZone<2>&);
extern template std::vector<CellWindow<3>> windows_to_try<3>(const UniformRefinementZone<3>&);
extern template bool window_held<2>(const RefinementResult<2>&);
extern template RefinementResult<2> two_refine_on_window<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                            const UniformRefinementZone<2>&, const RefinementOptions&,
                                                            const std::function<RefinementObserver<2>(int)>&,
                                                            const BeforeWindow<2>&);
extern template bool window_held<3>(const RefinementResult<3>&);
extern template RefinementResult<3> two_refine_on_window<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                            const UniformRefinementZone<3>&, const RefinementOptions&,
                                                            const std::function<RefinementObserver<3>(int)>&,
                                                            const BeforeWindow<3>&);
extern template ElementId whole_element<2>(const Mesh<2>&, ElementId);
extern template ElementId whole_element<3>(const Mesh<3>&, ElementId);
extern template NodeId whole_node<2>(const Mesh<2>&, NodeId);
extern template NodeId whole_node<3>(const Mesh<3>&, NodeId);
extern template WholeMesh<2> whole_mesh<2>(const Mesh<2>&);
extern template WholeMesh<3> whole_mesh<3>(const Mesh<3>&);

}  // namespace pillow
