#pragma once
/// @file smoothing_problem.inl
/// Bodies of smoothing_problem.hpp (instantiated in the layer's per-dimension .cpp).

#include "../numerics/index_box.hpp"
#include "smoothing_problem.hpp"

namespace pillow {

template <int D>
Point<D> SmoothingProblem<D>::centroid(ElementId e) const {
  Point<D> m = Point<D>::Zero();
  for (const auto& q : corners(e)) m += q / static_cast<double>(Cube<D>::corners);
  return m;
}

template <int D>
double SmoothingProblem<D>::depth_in_cell(const Point<D>& m, std::int64_t cell) const {
  const CornerPoints<D> c = grid_cell_corners(mesh->grid(), cell);
  std::optional<Point<D>> u;
  if (mesh->grid().uniform()) {  // unit cells: the reference coordinates are the offset from corner 0
    u = Point<D>(m - c[0]);
  } else {
    const double size = (c[Cube<D>::corners - 1] - c[0]).norm();
    u = reference_coordinates<D>(c, m, 1e-12 * size);
  }
  if (!u) return -std::numeric_limits<double>::infinity();
  return std::min(u->minCoeff(), 1 - u->maxCoeff());
}

template <int D>
bool SmoothingProblem<D>::centroid_in_cell(ElementId e) const {
  const std::int64_t cell = home_cell[static_cast<std::size_t>(e)];
  return cell >= 0 && depth_in_cell(centroid(e), cell) > kCellMargin;
}

template <int D>
bool SmoothingProblem<D>::centroids_kept(NodeId n) const {
  for (ElementId e : elements_of(n))
    if (home_cell[static_cast<std::size_t>(e)] >= 0 && !centroid_in_cell(e)) return false;
  return true;
}

template <int D>
CornerPoints<D> SmoothingProblem<D>::corners(ElementId e) const {
  CornerPoints<D> c;
  const auto& v = mesh->element(e);
  for (int k = 0; k < Cube<D>::corners; ++k) c[k] = x[v[k]];
  return c;
}

template <int D>
double SmoothingProblem<D>::global_min() const {
  double q = std::numeric_limits<double>::infinity();
  for (ElementId e = 0; e < mesh->element_count(); ++e) q = std::min(q, scaled_jacobian<D>(corners(e)));
  return q;
}

template <int D>
std::pair<double, double> SmoothingProblem<D>::min_and_low_tail(double fraction) const {
  std::vector<double> q(static_cast<std::size_t>(mesh->element_count()));
  for (ElementId e = 0; e < mesh->element_count(); ++e) q[static_cast<std::size_t>(e)] = scaled_jacobian<D>(corners(e));
  const double inf = std::numeric_limits<double>::infinity();
  if (q.empty()) return {inf, inf};
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(fraction * static_cast<double>(q.size())));
  std::nth_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(k - 1), q.end());
  double sum = 0, low = inf;  // the k smallest are q[0..k): the minimum is among them
  for (std::size_t i = 0; i < k; ++i) {
    sum += q[i];
    low = std::min(low, q[i]);
  }
  return {low, sum / static_cast<double>(k)};
}

template <int D>
bool SmoothingProblem<D>::edges_long_enough(NodeId n) const {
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

template <int D>
double SmoothingProblem<D>::shortest_edge(NodeId n) const {
  double s = std::numeric_limits<double>::infinity();
  for (ElementId e : elements_of(n)) {
    const auto& v = mesh->element(e);
    const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
    for (int d = 0; d < D; ++d) s = std::min(s, (x[v[Cube<D>::neighbour(k, d)]] - x[n]).norm());
  }
  return s;
}

template <int D>
bool SmoothingProblem<D>::in_own_facet(NodeId n, const Point<D>& v) const {
  const Point<D>& start = mesh->param(n);
  const unsigned axes = slide[static_cast<std::size_t>(n)];
  for (int a = 0; a < D; ++a) {
    if (!(axes >> a & 1)) {
      if (v[a] != start[a]) return false;
      continue;
    }
    const double lo = std::floor(start[a]);
    if (!(v[a] >= lo && v[a] <= lo + 1)) return false;
  }
  return true;
}

template <int D>
double SmoothingProblem<D>::shortest_parametric_edge(NodeId n) const {
  double s = std::numeric_limits<double>::infinity();
  for (ElementId e : elements_of(n)) {
    const auto& v = mesh->element(e);
    const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
    for (int d = 0; d < D; ++d) s = std::min(s, (u[v[Cube<D>::neighbour(k, d)]] - u[n]).norm());
  }
  return s;
}

template <int D>
bool planar_side_facets(const StructuredGrid<D>& grid, const Point<D>& u, int a) {
  if constexpr (D == 2) {
    return true;  // a facet is a segment
  } else {
    // Each facet's lowest corner: per tangent axis b, floor(u_b), and u_b - 1 too where u_b is a whole number.
    std::array<std::vector<double>, D> lows;
    for (int b = 0; b < D; ++b) {
      if (b == a) {
        lows[b] = {u[b]};
        continue;
      }
      const double f = std::floor(u[b]);
      for (double l : {f - 1, f})
        if ((l == f || f == u[b]) && l >= 0 && l <= grid.extent(b) - 1) lows[b].push_back(l);
    }
    const int b1 = (a + 1) % D, b2 = (a + 2) % D;
    for (double l1 : lows[b1])
      for (double l2 : lows[b2]) {
        Point<D> base;
        base[a] = u[a];
        base[b1] = l1;
        base[b2] = l2;
        const Point<D> e1 = Point<D>::Unit(b1), e2 = Point<D>::Unit(b2);
        const Point<D> x0 = grid.map(base), x1 = grid.map(Point<D>(base + e1)), x2 = grid.map(Point<D>(base + e2)),
                       x3 = grid.map(Point<D>(base + e1 + e2));
        const Point<D> d1 = x1 - x0, d2 = x2 - x0, d3 = x3 - x0;
        const double size = std::max({d1.norm(), d2.norm(), d3.norm()});
        if (!(std::abs(d1.cross(d2).dot(d3)) <= 1e-12 * size * size * size)) return false;
      }
    return true;
  }
}

template <int D>
bool boundary_facets_in_original_facets(const Mesh<D>& mesh, NodeId n, int a) {
  const Point<D>& u = mesh.param(n);
  for (ElementId e : mesh.elements_of_node(n))
    for (int f = 0; f < Cube<D>::facets; ++f) {
      const auto fn = mesh.facet_nodes(e, f);
      if (std::find(fn.begin(), fn.end(), n) == fn.end() ||
          !std::all_of(fn.begin(), fn.end(), [&](NodeId m) { return mesh.param(m)[a] == u[a]; }))
        continue;  // not a boundary facet of the side at n
      // The original facets holding n are, per tangent axis b, [floor(u_b), +1], and [u_b - 1, u_b] too where
      // u_b is a whole number; one of them must hold the whole facet.
      for (int b = 0; b < D; ++b) {
        if (b == a) continue;
        double lo = u[b], hi = u[b];
        for (NodeId m : fn) {
          lo = std::min(lo, mesh.param(m)[b]);
          hi = std::max(hi, mesh.param(m)[b]);
        }
        const double l = std::floor(u[b]);
        const bool held = (lo >= l && hi <= l + 1) || (l == u[b] && lo >= l - 1 && hi <= l);
        if (!held) return false;
      }
    }
  return true;
}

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

template <int D>
SmoothingProblem<D> smoothing_problem(const Mesh<D>& mesh, SmoothScope scope, const std::vector<char>* fixed) {
  SmoothingProblem<D> p;
  p.mesh = &mesh;
  p.x = mesh.points();
  const auto& grid = mesh.grid();
  bool flat[2 * D];
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) flat[2 * a + side] = flat_side(grid, a, side);
  const NodeId first_created = static_cast<NodeId>(grid.node_count());
  p.free.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.slide.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.u.resize(static_cast<std::size_t>(mesh.node_count()));
  for (NodeId n = 0; n < mesh.node_count(); ++n) p.u[static_cast<std::size_t>(n)] = mesh.param(n);
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    if (scope == SmoothScope::Created && n < first_created) continue;
    if (fixed && !fixed->empty() && (*fixed)[static_cast<std::size_t>(n)]) continue;
    const Point<D>& u = mesh.param(n);
    unsigned mask = (1u << D) - 1;
    int planes = 0;
    int curved = -1;  // the axis of a side that is not flat
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(u, a, side)) {
          ++planes;
          if (!flat[2 * a + side]) curved = a;
          mask &= ~(1u << a);
        }
    if (planes >= 2) continue;
    if (curved < 0) {
      p.free[static_cast<std::size_t>(n)] = mask;
      continue;
    }
    // A curved facet, or a facet of the mesh there that spans a crease of the side: a move would change the
    // volume the mesh's facets enclose.
    if (!planar_side_facets(grid, u, curved) || !boundary_facets_in_original_facets(mesh, n, curved)) continue;
    for (int a = 0; a < D; ++a)  // on a crease of the side along a: stays there
      if (std::floor(u[a]) == u[a]) mask &= ~(1u << a);
    p.slide[static_cast<std::size_t>(n)] = mask;
  }
  p.edge_floor.resize(static_cast<std::size_t>(mesh.node_count()));
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    p.edge_floor[static_cast<std::size_t>(n)] = kEdgeFloor * p.shortest_edge(n);
  // Each element's home: its original cell when that holds the centroid,
  // else the neighbour of it (sharing a face, an edge or a corner) that holds it deepest.
  p.home_cell.assign(static_cast<std::size_t>(mesh.element_count()), -1);
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const Point<D> m = p.centroid(e);
    const std::int64_t origin = mesh.info(e).cell;
    if (p.depth_in_cell(m, origin) > kCellMargin) {
      p.home_cell[static_cast<std::size_t>(e)] = origin;
      continue;
    }
    const Index<D> o = grid.cell_index(origin);
    Index<D> lo, hi;  // the 3^D block of cells around the original one, half-open
    for (int a = 0; a < D; ++a) {
      lo[a] = o[a] - 1;
      hi[a] = o[a] + 2;
    }
    double best = kCellMargin;
    for_each_index(lo, hi, [&](const Index<D>& c) {
      if (!grid.contains_cell(c)) return;
      const double depth = p.depth_in_cell(m, grid.cell_id(c));
      if (depth > best) {
        best = depth;
        p.home_cell[static_cast<std::size_t>(e)] = grid.cell_id(c);
      }
    });
  }
  return p;
}

}  // namespace pillow
