#pragma once
/// @file smoothing_problem.hpp
/// What a smoother may do to a refined mesh (issue 4; the thesis smoothed in
/// Cubit, §3.2): which nodes move, along which axes, and how a move is
/// judged. Shared by laplace.hpp, optimize.hpp and untangle.hpp.
///
/// Boundary rule (the domain stays exact): a node on one flat boundary plane
/// of the grid (a side whose nodes all share their coordinate on the side's
/// axis) slides within it, i.e. it keeps that coordinate; a node on two or
/// more boundary planes (a boundary edge or corner) stays fixed. A node on
/// one side that is not flat (a curved grid's, e.g. a shell's r = 2) slides
/// in parametric space within the facet of the original grid that holds it
/// (its side coordinate kept, the others inside that facet's unit range,
/// physical position the grid's map of it; anywhere on the side when the
/// side is one plane, e.g. a shell's x = 0), so it stays on the original
/// faceted boundary and no facet of the mesh comes to span one of its
/// creases; along an axis where it lies on a grid line of the side (a
/// crease) it stays, and where a facet holding it is not planar, or a facet
/// of the mesh at it bends across a crease between facets that are not
/// coplanar, it stays fixed, since a move would change the volume the
/// mesh's facets enclose (slides_on_side; `slide`; only `optimize` moves
/// these nodes).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "../kernel/mesh.hpp"
#include "../numerics/multilinear.hpp"
#include "../quality/element_quality.hpp"

namespace pillow {

/// Which nodes a smoother may move.
enum class SmoothScope {
  Created,  ///< the nodes the refinement created (every duplicate); original nodes stay
  All,      ///< every node the boundary rule allows
};

/// How far inside its cell (in the cell's reference coordinates) an element's centroid must stay.
inline constexpr double kCellMargin = 1e-6;

template <int D>
struct SmoothingProblem {
  const Mesh<D>* mesh = nullptr;
  std::vector<Point<D>> x;     ///< current physical positions, per node
  std::vector<unsigned> free;  ///< per node: bit a set when it may move along axis a
  /// Per node on one side that is not flat: bit a set when it slides along parametric axis a within its facet
  /// (the rule above); 0 for every other node. A node has `free` or `slide` bits, never both.
  std::vector<unsigned> slide;
  /// Per sliding node: 1 when its side is one plane (not one of constant coordinate, e.g. a shell's x = 0): it may
  /// then move anywhere on the side, across its facets; 0: within its facet.
  std::vector<char> whole_side;
  /// Current parametric positions of the sliding nodes (x is the grid's map of them); the mesh's for the others.
  std::vector<Point<D>> u;
  /// Per node: no edge at it may become shorter than this (kEdgeFloor times
  /// its shortest edge before smoothing). The scaled Jacobian does not see
  /// an edge collapse (a corner's unit edge vectors keep their angles), so
  /// without this floor the optimiser may shrink an edge to nothing.
  std::vector<double> edge_floor;
  /// Per element: the grid cell whose interior holds its centroid at the
  /// start (its original cell, or, for a transition element that leans into
  /// a neighbour, that neighbour of it), or -1 when no cell holds it by more
  /// than kCellMargin. Smoothing keeps every centroid in its home cell, so
  /// that it keeps what `pillowref check` counts in each cell (elements per
  /// cell, found by centroid: check/external/domain_checks.hpp): every Ω_URZ
  /// cell still holds its 2^D elements, and no element drifts into one.
  std::vector<std::int64_t> home_cell;
  /// For a mesh of a window of its grid (Mesh::window(), INTERPRETATIONS I31): the grid's cells beyond the
  /// window, each one element the refinement left as it was, and their common quality (every cell of a uniform
  /// grid has the same corner differences, so one cell's scaled Jacobian is every one's, bit for bit). The mesh
  /// measures (global_min, min_and_low_tail) count them, so that they are the whole grid's. No smoother moves
  /// their nodes: scope Created moves created nodes only, all inside the window, and `optimize` leaves a node
  /// whose elements are all untouched cells where it is (smooths_on_window() in smooth.hpp). 0 and +inf for a
  /// mesh of the whole grid.
  std::int64_t beyond = 0;
  double beyond_quality = std::numeric_limits<double>::infinity();
  /// Per node: 1 once a step moved it, or a patch of the worst-patch step reached it (its rings, movable or not:
  /// numerics/worst_patch_descent.hpp). On a window, smooth() tells from these whether the window held.
  std::vector<char> touched;
  void touch(NodeId n) { touched[static_cast<std::size_t>(n)] = 1; }

  /// How deep point `m` lies inside grid cell `cell`: the least reference
  /// coordinate distance to a face (negative outside, -inf when the map
  /// cannot be inverted).
  double depth_in_cell(const Point<D>& m, std::int64_t cell) const;
  /// Element e's centroid at positions x.
  Point<D> centroid(ElementId e) const;
  /// True when element e's centroid (at positions x) lies inside its home cell by more than kCellMargin.
  bool centroid_in_cell(ElementId e) const;
  /// True when every element at node n that must keep its centroid in its cell does.
  bool centroids_kept(NodeId n) const;

  int node_count() const { return static_cast<int>(x.size()); }
  const std::vector<ElementId>& elements_of(NodeId n) const { return mesh->elements_of_node(n); }

  CornerPoints<D> corners(ElementId e) const;
  /// Minimum scaled corner Jacobian over the mesh (and the cells beyond its window).
  double global_min() const;
  /// In one pass over the elements: the minimum scaled Jacobian and the
  /// mean of the worst `fraction` of the elements (at least one), the cells
  /// beyond the window among them. The mean is summed from the worst up,
  /// so that it depends on the elements' qualities alone, not on their
  /// order or on which of them a window holds.
  /// @return {minimum, low-tail mean}; {inf, inf} for an empty mesh
  std::pair<double, double> min_and_low_tail(double fraction) const;
  /// True when every edge at node n is at least its endpoints' floors.
  bool edges_long_enough(NodeId n) const;
  /// Shortest edge at node n (a length scale for its moves).
  double shortest_edge(NodeId n) const;
  /// True when parametric point v lies in sliding node n's facet: its slide axes within the unit range of the
  /// facet that held the node before smoothing (inside the side, off its edges, for a node of whole_side), its
  /// other coordinates those of the node.
  bool in_own_facet(NodeId n, const Point<D>& v) const;
  /// Shortest parametric edge at node n (the length scale of a sliding node's moves).
  double shortest_parametric_edge(NodeId n) const;
};

/// Fraction of a node's shortest edge before smoothing below which no edge at it may shrink.
inline constexpr double kEdgeFloor = 0.5;

/// True when node n, on side (a, side) of the grid and on no other, may slide within the facet of that side
/// that holds it: every facet of the side holding it (two along a crease) is planar (within 1e-12 of its size),
/// and every facet of the mesh at n on that side lies in the plane of one of them (none bends across a crease
/// between facets that are not coplanar). A move of n within its facet then keeps the volume the mesh encloses.
template <int D>
bool slides_on_side(const Mesh<D>& mesh, NodeId n, int a, int side);

/// True when every grid node of side (a, side) lies in one plane (within 1e-12 of the side's size).
template <int D>
bool planar_side(const StructuredGrid<D>& grid, int a, int side);

/// True when every grid node on side (a, side) has the same coordinate a.
template <int D>
bool flat_side(const StructuredGrid<D>& grid, int a, int side);

/// The smoothing problem of a refined mesh.
/// @param mesh   a refinement whose node parameters are still the preimages
///               of its positions (as two_refine leaves them); of the whole
///               grid, or of a window of a uniform grid (two_refine_on_window)
///               when no node is in `fixed` (smooth() checks the rest of
///               smooths_on_window()).
/// @param scope  which nodes may move.
/// @param fixed  per node, 1 for a node that stays whatever the scope; null or empty: none.
/// @throws std::logic_error for a mesh of a window with fixed nodes (a nested level's: they are the whole
///         grid's ids).
template <int D>
SmoothingProblem<D> smoothing_problem(const Mesh<D>& mesh, SmoothScope scope, const std::vector<char>* fixed = nullptr);

extern template struct SmoothingProblem<2>;
extern template struct SmoothingProblem<3>;
extern template bool flat_side<2>(const StructuredGrid<2>& grid, int a, int side);
extern template bool flat_side<3>(const StructuredGrid<3>& grid, int a, int side);
extern template bool planar_side<2>(const StructuredGrid<2>& grid, int a, int side);
extern template bool planar_side<3>(const StructuredGrid<3>& grid, int a, int side);
extern template bool slides_on_side<2>(const Mesh<2>& mesh, NodeId n, int a, int side);
extern template bool slides_on_side<3>(const Mesh<3>& mesh, NodeId n, int a, int side);
extern template SmoothingProblem<2> smoothing_problem<2>(const Mesh<2>& mesh, SmoothScope scope,
                                                           const std::vector<char>* fixed);
extern template SmoothingProblem<3> smoothing_problem<3>(const Mesh<3>& mesh, SmoothScope scope,
                                                           const std::vector<char>* fixed);

}  // namespace pillow
