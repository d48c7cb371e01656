#pragma once
/// @file smoothing_problem.inl
/// Bodies of smoothing_problem.hpp (instantiated in the layer's per-dimension .cpp).

#include "../numerics/facet_normal.hpp"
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
  return depth_in_grid_cell(mesh->grid(), m, cell);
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
  double q = beyond > 0 ? beyond_quality : std::numeric_limits<double>::infinity();
  for (ElementId e = 0; e < mesh->element_count(); ++e) q = std::min(q, scaled_jacobian<D>(corners(e)));
  return q;
}

template <int D>
std::pair<double, double> SmoothingProblem<D>::min_and_low_tail(double fraction) const {
  std::vector<double> q(static_cast<std::size_t>(mesh->element_count()));
  for (ElementId e = 0; e < mesh->element_count(); ++e) q[static_cast<std::size_t>(e)] = scaled_jacobian<D>(corners(e));
  const double inf = std::numeric_limits<double>::infinity();
  const auto others = static_cast<std::size_t>(beyond);  // the cells beyond the window, each of beyond_quality
  const std::size_t total = q.size() + others;
  if (total == 0) return {inf, inf};
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(fraction * static_cast<double>(total)));
  // The k smallest of the mesh's qualities and the others', summed in increasing order (equal values in any
  // order give the same sum): the window's smallest sorted, merged with the others' run of equal values.
  const std::size_t held = std::min(k, q.size());
  std::partial_sort(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(held), q.end());
  double sum = 0;
  std::size_t i = 0, j = 0;
  for (std::size_t taken = 0; taken < k; ++taken)
    if (j < others && (i == held || beyond_quality < q[i])) {
      sum += beyond_quality;
      ++j;
    } else {
      sum += q[i++];
    }
  const double low = held > 0 && !(others > 0 && beyond_quality < q[0]) ? q[0] : beyond_quality;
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
    if (whole_side[static_cast<std::size_t>(n)]) {  // anywhere on the side but its edges (another side)
      if (!(v[a] > 0 && v[a] < mesh->grid().extent(a))) return false;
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

namespace detail {
/// The plane of the facet on side (a, side) of grid cell `cell`: its unit normal and its first corner, or nullopt
/// when the facet is degenerate or (3D) not planar within 1e-12 of its size.
template <int D>
std::optional<std::pair<Point<D>, Point<D>>> side_facet_plane(const StructuredGrid<D>& grid, const Index<D>& cell,
                                                              int a, int side) {
  const CornerPoints<D> x = grid_cell_corners(grid, grid.cell_id(cell));
  FacetPoints<D> q;
  for (int k = 0; k < Cube<D>::corners_per_facet; ++k) q[k] = x[Cube<D>::facet_corner(2 * a + side, k)];
  Point<D> normal = facet_mean_normal<D>(q);
  double size = 0;
  for (const auto& y : q) size = std::max(size, (y - q[0]).norm());
  if (!(normal.norm() > 0)) return std::nullopt;
  normal /= normal.norm();
  for (const auto& y : q)
    if (!(std::abs(normal.dot(y - q[0])) <= 1e-12 * size)) return std::nullopt;
  return std::make_pair(normal, q[0]);
}
}  // namespace detail

template <int D>
bool slides_on_side(const Mesh<D>& mesh, NodeId n, int a, int side) {
  const StructuredGrid<D>& grid = mesh.grid();
  const Point<D>& u = mesh.param(n);
  // The facets of the side holding n: per tangent axis b the cell layer floor(u_b), and u_b - 1 too where u_b is
  // a whole number; along a the cell layer at the side. Each must be planar; its plane (unit normal, a point).
  Index<D> lo, hi;
  for (int b = 0; b < D; ++b) {
    const int f = static_cast<int>(std::floor(u[b]));
    lo[b] = b == a ? (side ? grid.extent(a) - 1 : 0) : std::max(0, f == u[b] ? f - 1 : f);
    hi[b] = b == a ? lo[b] + 1 : std::min(grid.extent(b), f + 1);
  }
  std::vector<std::pair<Point<D>, Point<D>>> planes;
  bool planar = true;
  for_each_index(lo, hi, [&](const Index<D>& c) {
    const auto plane = detail::side_facet_plane<D>(grid, c, a, side);
    planar = planar && plane.has_value();
    if (plane) planes.push_back(*plane);
  });
  if (!planar || planes.empty()) return false;
  // Every facet of the mesh at n on the side lies in one of those planes (a facet spanning a crease does not).
  const CornerPoints<D> cell = grid_cell_corners(grid, grid.cell_id(lo));
  const double size = (cell[Cube<D>::corners - 1] - cell[0]).norm();
  for (ElementId e : mesh.elements_of_node(n))
    for (int f = 0; f < Cube<D>::facets; ++f) {
      const auto fn = mesh.facet_nodes(e, f);
      if (std::find(fn.begin(), fn.end(), n) == fn.end() ||
          !std::all_of(fn.begin(), fn.end(), [&](NodeId m) { return grid.on_boundary(mesh.param(m), a, side); }))
        continue;
      const bool in_one = std::any_of(planes.begin(), planes.end(), [&](const auto& pl) {
        return std::all_of(fn.begin(), fn.end(),
                           [&](NodeId m) { return std::abs(pl.first.dot(mesh.x(m) - pl.second)) <= 1e-12 * size; });
      });
      if (!in_one) return false;
    }
  return true;
}

template <int D>
bool planar_side(const StructuredGrid<D>& grid, int a, int side) {
  // The plane of the side's first facet; every grid node of the side within 1e-12 of the side's size of it.
  Index<D> first{};
  first[a] = side ? grid.extent(a) - 1 : 0;
  const auto plane = detail::side_facet_plane<D>(grid, first, a, side);
  if (!plane) return false;
  std::vector<Point<D>> on_side;
  for (std::int64_t k = 0; k < grid.node_count(); ++k) {
    const Point<D> p = grid.node_index_to_param(k);
    if (grid.on_boundary(p, a, side)) on_side.push_back(grid.map(p));
  }
  double size = 0;
  for (const auto& y : on_side) size = std::max(size, (y - plane->second).norm());
  return std::all_of(on_side.begin(), on_side.end(),
                     [&](const Point<D>& y) { return std::abs(plane->first.dot(y - plane->second)) <= 1e-12 * size; });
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
  const bool windowed = !mesh.window().is_whole(mesh.grid().extents());
  if (windowed && fixed && !fixed->empty())
    throw std::logic_error("smoothing a mesh of a window of its grid with fixed nodes (smooths_on_window())");
  SmoothingProblem<D> p;
  p.mesh = &mesh;
  if (windowed) {
    p.beyond = mesh.grid().cell_count() - mesh.window().cell_count();
    p.beyond_quality = scaled_jacobian<D>(
        grid_cell_corners(mesh.grid(), mesh.grid().cell_id(mesh.window().first_cell_beyond(mesh.grid().extents()))));
  }
  p.x = mesh.points();
  const auto& grid = mesh.grid();
  bool flat[2 * D], planar[2 * D];
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) {
      flat[2 * a + side] = flat_side(grid, a, side);
      planar[2 * a + side] = flat[2 * a + side] || planar_side(grid, a, side);
    }
  const NodeId first_created = mesh.original_node_count();
  p.free.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.slide.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.whole_side.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.touched.assign(static_cast<std::size_t>(mesh.node_count()), 0);
  p.u.resize(static_cast<std::size_t>(mesh.node_count()));
  for (NodeId n = 0; n < mesh.node_count(); ++n) p.u[static_cast<std::size_t>(n)] = mesh.param(n);
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    if (scope == SmoothScope::Created && n < first_created) continue;
    if (fixed && !fixed->empty() && (*fixed)[static_cast<std::size_t>(n)]) continue;
    const Point<D>& u = mesh.param(n);
    unsigned mask = (1u << D) - 1;
    int planes = 0;
    int curved = -1, curved_side = 0;  // a side that is not flat
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(u, a, side)) {
          ++planes;
          if (!flat[2 * a + side]) {
            curved = a;
            curved_side = side;
          }
          mask &= ~(1u << a);
        }
    if (planes >= 2) continue;
    if (curved < 0) {
      p.free[static_cast<std::size_t>(n)] = mask;
      continue;
    }
    if (planar[2 * curved + curved_side]) {  // one plane, though not one of constant coordinate: anywhere on it
      p.slide[static_cast<std::size_t>(n)] = mask;
      p.whole_side[static_cast<std::size_t>(n)] = 1;
      continue;
    }
    if (!slides_on_side(mesh, n, curved, curved_side)) continue;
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
