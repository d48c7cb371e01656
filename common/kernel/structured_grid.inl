#pragma once
/// @file structured_grid.inl
/// Bodies of structured_grid.hpp (instantiated in kernel2.cpp, kernel3.cpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "../numerics/multilinear.hpp"
#include "structured_grid.hpp"

namespace pillow {

template <int D>
StructuredGrid<D>::StructuredGrid(Index<D> extents) : extents_(extents) {
  std::int64_t n = 1;
  for (int d = 0; d < D; ++d) {
    if (extents[d] < 1)
      throw std::invalid_argument("grid extent along axis " + std::to_string(d + 1) + " must be at least 1");
    n *= extents[d] + 1;
    if (n > kMaxNodes)
      throw std::invalid_argument("grid is too large: more than " + std::to_string(kMaxNodes) + " nodes");
    node_extents_[d] = extents[d] + 1;
  }
  node_count_ = n;
}

template <int D>
StructuredGrid<D>::StructuredGrid(Index<D> extents, std::vector<Point<D>> nodes) : StructuredGrid(extents) {
  if (static_cast<std::int64_t>(nodes.size()) != node_count_)
    throw std::invalid_argument("expected " + std::to_string(node_count_) + " node coordinates, got " +
                                std::to_string(nodes.size()));
  nodes_ = std::move(nodes);
  uniform_ = false;
}

template <int D>
std::vector<Point<D>> StructuredGrid<D>::nodes() const {
  if (!uniform_) return nodes_;
  std::vector<Point<D>> out(static_cast<std::size_t>(node_count_));
  for (std::int64_t k = 0; k < node_count_; ++k) out[static_cast<std::size_t>(k)] = node_index_to_param(k);
  return out;
}

template <int D>
std::int64_t StructuredGrid<D>::cell_count() const {
  std::int64_t n = 1;
  for (int d = 0; d < D; ++d) n *= extents_[d];
  return n;
}

template <int D>
bool StructuredGrid<D>::contains_cell(const Index<D>& c) const {
  for (int d = 0; d < D; ++d)
    if (c[d] < 0 || c[d] >= extents_[d]) return false;
  return true;
}

template <int D>
Point<D> StructuredGrid<D>::node_index_to_param(std::int64_t id) const {
  const Index<D> n = multi_index(node_extents_, id);
  Point<D> p;
  for (int d = 0; d < D; ++d) p[d] = static_cast<double>(n[d]);
  return p;
}

template <int D>
void StructuredGrid<D>::interpolated_cell(const Point<D>& p, CornerPoints<D>& x, Point<D>& u) const {
  Index<D> cell{};
  for (int d = 0; d < D; ++d) {
    const int i = std::clamp(static_cast<int>(std::floor(p[d])), 0, extents_[d] - 1);
    cell[d] = i;
    u[d] = p[d] - i;
  }
  for (int c = 0; c < Cube<D>::corners; ++c) {
    Index<D> n = cell;
    for (int d = 0; d < D; ++d) n[d] += Cube<D>::coordinate(c, d);
    x[c] = nodes_[static_cast<std::size_t>(node_id(n))];
  }
}

template <int D>
Point<D> StructuredGrid<D>::map(const Point<D>& p) const {
  if (uniform_) return p;
  CornerPoints<D> x;
  Point<D> u;
  interpolated_cell(p, x, u);
  return multilinear_point<D, D>(x, u);
}

template <int D>
Eigen::Matrix<double, D, D> StructuredGrid<D>::map_tangents(const Point<D>& p) const {
  if (uniform_) return Eigen::Matrix<double, D, D>::Identity();
  CornerPoints<D> x;
  Point<D> u;
  interpolated_cell(p, x, u);
  return multilinear_tangents<D, D>(x, u);
}

template <int D>
CornerPoints<D> grid_cell_corners(const StructuredGrid<D>& grid, std::int64_t id) {
  const Index<D> c = grid.cell_index(id);
  CornerPoints<D> x;
  for (int k = 0; k < Cube<D>::corners; ++k) {
    Index<D> n = c;
    for (int d = 0; d < D; ++d) n[d] += Cube<D>::coordinate(k, d);
    if (grid.uniform()) {
      for (int d = 0; d < D; ++d) x[k][d] = static_cast<double>(n[d]);  // node() without its division
    } else {
      x[k] = grid.node(grid.node_id(n));
    }
  }
  return x;
}

template <int D>
LinearisedCellDepth<D>::LinearisedCellDepth(const StructuredGrid<D>& grid, std::int64_t cell, const Point<D>& at)
    : start(at) {
  const CornerPoints<D> c = grid_cell_corners(grid, cell);
  const std::optional<Point<D>> u = reference_coordinates<D>(c, at, 1e-12 * (c[Cube<D>::corners - 1] - c[0]).norm());
  reference = u ? *u : Point<D>::Zero();
  inverse = multilinear_jacobian<D>(c, reference).inverse();
  valid = u && inverse.allFinite();
}

template <int D>
double LinearisedCellDepth<D>::operator()(const Point<D>& m) const {
  if (!valid) return -std::numeric_limits<double>::infinity();
  const Point<D> u = reference + inverse * (m - start);
  return std::min(u.minCoeff(), 1 - u.maxCoeff());
}

template <int D>
Point<D> LinearisedCellDepth<D>::gradient(const Point<D>& m) const {
  if (!valid) return Point<D>::Zero();
  const Point<D> u = reference + inverse * (m - start);
  int axis = 0;
  double depth = std::numeric_limits<double>::infinity(), sign = 1;
  for (int d = 0; d < D; ++d) {
    if (u[d] < depth) depth = u[d], axis = d, sign = 1;
    if (1 - u[d] < depth) depth = 1 - u[d], axis = d, sign = -1;
  }
  return sign * inverse.row(axis).transpose();
}

template <int D>
double depth_in_grid_cell(const StructuredGrid<D>& grid, const Point<D>& m, std::int64_t cell) {
  const CornerPoints<D> c = grid_cell_corners(grid, cell);
  std::optional<Point<D>> u;
  if (grid.uniform()) {  // unit cells: the reference coordinates are the offset from corner 0
    u = Point<D>(m - c[0]);
  } else {
    const double size = (c[Cube<D>::corners - 1] - c[0]).norm();
    u = reference_coordinates<D>(c, m, 1e-12 * size);
  }
  if (!u) return -std::numeric_limits<double>::infinity();
  return std::min(u->minCoeff(), 1 - u->maxCoeff());
}

}  // namespace pillow
