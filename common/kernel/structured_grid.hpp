#pragma once
/// @file structured_grid.hpp
/// The structured grid of N_1 x ... x N_D original cells (SPEC §1 "Grid";
/// thesis §1.3: overlay grids are structured).
///
/// Nodes are numbered lexicographically with axis 0 fastest. Node coordinates
/// are uniform (unit spacing) by default or supplied by the user; any
/// positively oriented structured grid is accepted. Points of the mesh are
/// kept in *parametric* (index-space) coordinates, where original cell c
/// occupies [c, c+1]^D, and mapped to physical space by the multilinear
/// interpolation of the containing cell (map()).

#include <cstdint>
#include <vector>

#include "../numerics/corner_jacobian.hpp"
#include "../numerics/cube.hpp"
#include "../numerics/index_box.hpp"
#include "../numerics/point.hpp"

namespace pillow {

/// Largest grid accepted (nodes), so that a mistyped extent fails at once
/// instead of exhausting memory; refinement adds nodes on top of this.
inline constexpr std::int64_t kMaxNodes = std::int64_t{1} << 25;

/// Largest coordinate magnitude accepted in a node: beyond it a corner
/// Jacobian (a product of D edge vectors) or a metric's squared norms could
/// overflow a double.
inline constexpr double kMaxCoordinate = 1e100;

template <int D>
class StructuredGrid {
 public:
  /// Uniform grid with unit spacing and origin 0.
  /// @param extents  number of cells per axis, each >= 1.
  /// @throws std::invalid_argument when an extent is below 1 or the grid has more than kMaxNodes nodes.
  explicit StructuredGrid(Index<D> extents);

  /// Grid with user node coordinates.
  /// @param extents  cells per axis.
  /// @param nodes    prod(extents+1) points, lexicographic with axis 0 fastest.
  /// @pre every cell is positively oriented (checked by the caller, see
  ///      check/input_grid.hpp).
  StructuredGrid(Index<D> extents, std::vector<Point<D>> nodes);

  const Index<D>& extents() const { return extents_; }
  int extent(int d) const { return extents_[d]; }
  bool uniform() const { return uniform_; }

  std::int64_t cell_count() const;
  std::int64_t node_count() const { return node_count_; }

  std::int64_t cell_id(const Index<D>& c) const { return linear_index(extents_, c); }
  Index<D> cell_index(std::int64_t id) const { return multi_index(extents_, id); }
  bool contains_cell(const Index<D>& c) const;
  std::int64_t node_id(const Index<D>& n) const { return linear_index(node_extents_, n); }
  /// Parametric position of node `id`: its index.
  Point<D> node_index_to_param(std::int64_t id) const;
  /// Physical position of node `id`: its index on the uniform grid (which stores no coordinates: a refinement on a
  /// window touches only the nodes of the window), the user's coordinates otherwise.
  Point<D> node(std::int64_t id) const {
    return uniform_ ? node_index_to_param(id) : nodes_[static_cast<std::size_t>(id)];
  }
  /// Every node's physical position, in id order.
  std::vector<Point<D>> nodes() const;

  /// Physical position of a parametric point.
  /// @param p  parametric coordinates, p_d in [0, N_d].
  /// @return the multilinear interpolation of the containing cell's corners
  ///         (continuous across cells; exact identity on the uniform grid).
  Point<D> map(const Point<D>& p) const;

  /// The derivative of map() at p: column d is d map / d p_d, in the cell map() interpolates (the identity on
  /// the uniform grid). Continuous along p_d within a cell and, for a multilinear map, along the axes p lies on
  /// a grid plane of.
  Eigen::Matrix<double, D, D> map_tangents(const Point<D>& p) const;

  /// True when parametric coordinate p_d lies on the domain boundary x_d = 0
  /// (side 0) or x_d = N_d (side 1).
  bool on_boundary(const Point<D>& p, int d, int side) const { return p[d] == (side ? extents_[d] : 0); }

 private:
  Index<D> extents_;
  Index<D> node_extents_;  ///< extents + 1
  std::int64_t node_count_ = 0;
  std::vector<Point<D>> nodes_;  ///< empty on the uniform grid
  bool uniform_ = true;
  /// The cell map() interpolates at p (the one whose floor p is in, clamped to the grid), its corners and p's
  /// coordinates in it.
  void interpolated_cell(const Point<D>& p, CornerPoints<D>& corners, Point<D>& local) const;
};

/// The corner points of cell `id` of a structured grid, in the internal order.
template <int D>
CornerPoints<D> grid_cell_corners(const StructuredGrid<D>& grid, std::int64_t id);

/// How deep physical point m lies inside grid cell `cell`: the least distance of its reference coordinates in
/// the cell to a face (negative outside; -inf when the cell's map cannot be inverted there).
template <int D>
double depth_in_grid_cell(const StructuredGrid<D>& grid, const Point<D>& m, std::int64_t cell);

/// A point's depth in a grid cell by the linearisation of the cell map's inverse about a start point:
/// inverting the map (depth_in_grid_cell) is the cost of a descent that keeps centroids in their cells, and
/// away from the cell's faces the linearisation is as good a guide.
template <int D>
struct LinearisedCellDepth {
  Point<D> start = Point<D>::Zero();                                          ///< the start point
  Point<D> reference = Point<D>::Zero();                                      ///< its reference coordinates in the cell
  Eigen::Matrix<double, D, D> inverse = Eigen::Matrix<double, D, D>::Zero();  ///< the cell map's Jacobian's, there
  bool valid = false;  ///< false where the map could not be inverted at the start
  /// @param cell  the cell's id; @param at  the start point.
  LinearisedCellDepth(const StructuredGrid<D>& grid, std::int64_t cell, const Point<D>& at);
  LinearisedCellDepth() = default;
  /// The linearised depth of m (-inf when not valid).
  double operator()(const Point<D>& m) const;
  /// Its gradient at m: the row of `inverse` of the nearest face's axis, signed (0 when not valid).
  Point<D> gradient(const Point<D>& m) const;
};

extern template class StructuredGrid<2>;
extern template class StructuredGrid<3>;
extern template CornerPoints<2> grid_cell_corners<2>(const StructuredGrid<2>&, std::int64_t);
extern template CornerPoints<3> grid_cell_corners<3>(const StructuredGrid<3>&, std::int64_t);
extern template struct LinearisedCellDepth<2>;
extern template struct LinearisedCellDepth<3>;
extern template double depth_in_grid_cell<2>(const StructuredGrid<2>&, const Point<2>&, std::int64_t);
extern template double depth_in_grid_cell<3>(const StructuredGrid<3>&, const Point<3>&, std::int64_t);

}  // namespace pillow
