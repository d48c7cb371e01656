#pragma once
/// @file smoothing_problem.hpp
/// What a smoother may do to a refined mesh (issue 4; the thesis smoothed in
/// Cubit, §3.2): which nodes move, along which axes, and how a move is
/// judged. Shared by laplace.hpp, optimize.hpp and untangle.hpp.
///
/// Boundary rule (the domain stays exact): a node on one flat boundary plane
/// of the grid (a side whose nodes all share their coordinate on the side's
/// axis) slides within it, i.e. it keeps that coordinate; a node on two or
/// more boundary planes (a boundary edge or corner), or on a side that is not
/// flat, stays fixed.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../kernel/mesh.hpp"
#include "../numerics/multilinear_inverse.hpp"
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
  std::vector<Point<D>> x;        ///< current physical positions, per node
  std::vector<unsigned> free;     ///< per node: bit a set when it may move along axis a
  /// Per node: no edge at it may become shorter than this (kEdgeFloor times
  /// its shortest edge before smoothing). The scaled Jacobian does not see
  /// an edge collapse (a corner's unit edge vectors keep their angles), so
  /// without this floor the optimiser may shrink an edge to nothing.
  std::vector<double> edge_floor;
  /// Per element: its centroid must stay inside its original cell (true
  /// when it was inside at the start), so that smoothing keeps what the
  /// refinement made of each cell: every Ω_URZ cell still holds its 2^D
  /// elements, found by centroid (check/external/domain_checks.hpp).
  std::vector<char> keep_in_cell;

  /// The original cell of element e, as the grid places it.
  CornerPoints<D> cell_corners(ElementId e) const { return grid_cell_corners(mesh->grid(), mesh->info(e).cell); }
  /// True when element e's centroid (at positions x) lies strictly inside its original cell.
  bool centroid_in_cell(ElementId e) const {
    Point<D> m = Point<D>::Zero();
    for (const auto& q : corners(e)) m += q / static_cast<double>(Cube<D>::corners);
    const CornerPoints<D> cell = cell_corners(e);
    if (mesh->grid().uniform()) {  // unit cells: the reference coordinates are the offset from corner 0
      const Point<D> u = m - cell[0];
      return u.minCoeff() > kCellMargin && u.maxCoeff() < 1 - kCellMargin;
    }
    const double size = (cell[Cube<D>::corners - 1] - cell[0]).norm();
    const auto u = reference_coordinates<D>(cell, m, 1e-12 * size);
    return u && u->minCoeff() > kCellMargin && u->maxCoeff() < 1 - kCellMargin;
  }
  /// True when every element at node n that must keep its centroid in its cell does.
  bool centroids_kept(NodeId n) const {
    for (ElementId e : elements_of(n))
      if (keep_in_cell[static_cast<std::size_t>(e)] && !centroid_in_cell(e)) return false;
    return true;
  }

  int node_count() const { return static_cast<int>(x.size()); }
  const std::vector<ElementId>& elements_of(NodeId n) const { return mesh->elements_of_node(n); }

  CornerPoints<D> corners(ElementId e) const {
    CornerPoints<D> c;
    const auto& v = mesh->element(e);
    for (int k = 0; k < Cube<D>::corners; ++k) c[k] = x[v[k]];
    return c;
  }
  /// Minimum scaled corner Jacobian over the mesh.
  double global_min() const {
    double q = std::numeric_limits<double>::infinity();
    for (ElementId e = 0; e < mesh->element_count(); ++e) q = std::min(q, scaled_jacobian<D>(corners(e)));
    return q;
  }
  /// True when every edge at node n is at least its endpoints' floors.
  bool edges_long_enough(NodeId n) const {
    for (ElementId e : elements_of(n)) {
      const auto& v = mesh->element(e);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
      for (int d = 0; d < D; ++d) {
        const NodeId m = v[Cube<D>::neighbour(k, d)];
        if (!((x[m] - x[n]).norm() >= std::max(edge_floor[n], edge_floor[m]))) return false;
      }
    }
    return true;
  }
  /// Shortest edge at node n (a length scale for its moves).
  double shortest_edge(NodeId n) const {
    double s = std::numeric_limits<double>::infinity();
    for (ElementId e : elements_of(n)) {
      const auto& v = mesh->element(e);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
      for (int d = 0; d < D; ++d) s = std::min(s, (x[v[Cube<D>::neighbour(k, d)]] - x[n]).norm());
    }
    return s;
  }
};

/// Fraction of a node's shortest edge before smoothing below which no edge at it may shrink.
inline constexpr double kEdgeFloor = 0.5;

/// True when every grid node on side (a, side) has the same coordinate a.
template <int D>
bool flat_side(const StructuredGrid<D>& grid, int a, int side) {
  if (grid.uniform()) return true;
  double value = std::numeric_limits<double>::quiet_NaN();
  for (std::int64_t k = 0; k < grid.node_count(); ++k) {
    const Point<D> p = grid.node_index_to_param(k);
    if (!grid.on_boundary(p, a, side)) continue;
    const double v = grid.map(p)[a];
    if (std::isnan(value)) value = v;
    if (v != value) return false;
  }
  return true;
}

/// The smoothing problem of a refined mesh.
/// @param mesh   a refinement whose node parameters are still the preimages
///               of its positions (as two_refine leaves them).
/// @param scope  which nodes may move.
template <int D>
SmoothingProblem<D> smoothing_problem(const Mesh<D>& mesh, SmoothScope scope) {
  SmoothingProblem<D> p;
  p.mesh = &mesh;
  p.x = mesh.points();
  const auto& grid = mesh.grid();
  bool flat[2 * D];
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) flat[2 * a + side] = flat_side(grid, a, side);
  const NodeId first_created = static_cast<NodeId>(grid.node_count());
  p.free.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    if (scope == SmoothScope::Created && n < first_created) continue;
    unsigned mask = (1u << D) - 1;
    int planes = 0;
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(n), a, side)) {
          ++planes;
          mask &= flat[2 * a + side] ? ~(1u << a) : 0u;
        }
    p.free[static_cast<std::size_t>(n)] = planes >= 2 ? 0u : mask;
  }
  p.edge_floor.resize(static_cast<std::size_t>(mesh.node_count()));
  for (NodeId n = 0; n < mesh.node_count(); ++n) p.edge_floor[static_cast<std::size_t>(n)] = kEdgeFloor * p.shortest_edge(n);
  p.keep_in_cell.resize(static_cast<std::size_t>(mesh.element_count()));
  for (ElementId e = 0; e < mesh.element_count(); ++e) p.keep_in_cell[static_cast<std::size_t>(e)] = p.centroid_in_cell(e);
  return p;
}

}  // namespace pillow
