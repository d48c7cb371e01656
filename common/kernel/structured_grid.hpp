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

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "../numerics/corner_jacobian.hpp"
#include "../numerics/cube.hpp"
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
  explicit StructuredGrid(Index<D> extents) : extents_(extents) {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) {
      if (extents[d] < 1) throw std::invalid_argument("grid extent along axis " + std::to_string(d + 1) + " must be at least 1");
      n *= extents[d] + 1;
      if (n > kMaxNodes) throw std::invalid_argument("grid is too large: more than " + std::to_string(kMaxNodes) + " nodes");
    }
    nodes_.resize(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k) nodes_[k] = node_index_to_param(k);
  }

  /// Grid with user node coordinates.
  /// @param extents  cells per axis.
  /// @param nodes    prod(extents+1) points, lexicographic with axis 0 fastest.
  /// @pre every cell is positively oriented (checked by the caller, see
  ///      check/input_grid.hpp).
  StructuredGrid(Index<D> extents, std::vector<Point<D>> nodes) : StructuredGrid(extents) {
    if (nodes.size() != nodes_.size())
      throw std::invalid_argument("expected " + std::to_string(nodes_.size()) + " node coordinates, got " + std::to_string(nodes.size()));
    nodes_ = std::move(nodes);
    uniform_ = false;
  }

  const Index<D>& extents() const { return extents_; }
  int extent(int d) const { return extents_[d]; }
  bool uniform() const { return uniform_; }

  std::int64_t cell_count() const {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) n *= extents_[d];
    return n;
  }
  std::int64_t node_count() const { return static_cast<std::int64_t>(nodes_.size()); }

  std::int64_t cell_id(const Index<D>& c) const {
    std::int64_t id = 0;
    for (int d = D - 1; d >= 0; --d) id = id * extents_[d] + c[d];
    return id;
  }
  Index<D> cell_index(std::int64_t id) const {
    Index<D> c{};
    for (int d = 0; d < D; ++d) {
      c[d] = static_cast<int>(id % extents_[d]);
      id /= extents_[d];
    }
    return c;
  }
  bool contains_cell(const Index<D>& c) const {
    for (int d = 0; d < D; ++d)
      if (c[d] < 0 || c[d] >= extents_[d]) return false;
    return true;
  }
  std::int64_t node_id(const Index<D>& n) const {
    std::int64_t id = 0;
    for (int d = D - 1; d >= 0; --d) id = id * (extents_[d] + 1) + n[d];
    return id;
  }
  Point<D> node_index_to_param(std::int64_t id) const {
    Point<D> p;
    for (int d = 0; d < D; ++d) {
      p[d] = static_cast<double>(id % (extents_[d] + 1));
      id /= extents_[d] + 1;
    }
    return p;
  }
  const Point<D>& node(std::int64_t id) const { return nodes_[static_cast<std::size_t>(id)]; }
  const std::vector<Point<D>>& nodes() const { return nodes_; }

  /// Physical position of a parametric point.
  /// @param p  parametric coordinates, p_d in [0, N_d].
  /// @return the multilinear interpolation of the containing cell's corners
  ///         (continuous across cells; exact identity on the uniform grid).
  Point<D> map(const Point<D>& p) const {
    if (uniform_) return p;
    Index<D> cell{};
    Point<D> u;
    for (int d = 0; d < D; ++d) {
      const int i = std::clamp(static_cast<int>(std::floor(p[d])), 0, extents_[d] - 1);
      cell[d] = i;
      u[d] = p[d] - i;
    }
    Point<D> x = Point<D>::Zero();
    for (int c = 0; c < Cube<D>::corners; ++c) {
      double w = 1;
      Index<D> n = cell;
      for (int d = 0; d < D; ++d) {
        const int b = Cube<D>::coordinate(c, d);
        n[d] += b;
        w *= b ? u[d] : 1 - u[d];
      }
      x += w * nodes_[static_cast<std::size_t>(node_id(n))];
    }
    return x;
  }

  /// True when parametric coordinate p_d lies on the domain boundary x_d = 0
  /// (side 0) or x_d = N_d (side 1).
  bool on_boundary(const Point<D>& p, int d, int side) const { return p[d] == (side ? extents_[d] : 0); }

 private:
  Index<D> extents_;
  std::vector<Point<D>> nodes_;
  bool uniform_ = true;
};

/// The corner points of cell `id` of a structured grid, in the internal order.
template <int D>
CornerPoints<D> grid_cell_corners(const StructuredGrid<D>& grid, std::int64_t id) {
  const Index<D> c = grid.cell_index(id);
  CornerPoints<D> x;
  for (int k = 0; k < Cube<D>::corners; ++k) {
    Index<D> n = c;
    for (int d = 0; d < D; ++d) n[d] += Cube<D>::coordinate(k, d);
    x[k] = grid.node(grid.node_id(n));
  }
  return x;
}

}  // namespace pillow
