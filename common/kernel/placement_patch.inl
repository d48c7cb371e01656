#pragma once
/// @file placement_patch.inl
/// Body of place_worst_patches() (placement_patch.hpp): placement's problem for the shared patch step
/// (numerics/worst_patch_descent.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "../numerics/worst_patch_descent.hpp"
#include "placement_patch.hpp"

namespace pillow {

namespace detail {

/// The patch step's problem under placement's rules (placement_patch.hpp; worst_patch_descent.hpp's Problem).
/// Every element adds (1/q)^16 over its corners and (3D) centre, in physical space and, on a grid that is not
/// the uniform one, in parametric space (placement judges both: PlacementCorners), and a barrier on each edge
/// (r its length over its floor, a = 1); every moving node adds one on its depth in its parametric cell along
/// the axes it moves along (a = 0). Each barrier is `barrier` times ((b - r) / (r - a))^2 (patch_barrier), b
/// the lesser of r at the patch's start and 2 (edges) or kParametricCellBarrier (cells).
template <int D>
struct PlacementPatchProblem {
  static constexpr int kEdges = Cube<D>::edges;
  Mesh<D>& mesh;
  const StructuredGrid<D>& grid;
  NodeId grid_nodes;
  bool parametric_too;
  std::vector<Point<D>> u, x;      // per node: parametric and physical position
  std::vector<unsigned> free;      // per node: the axes it moves along (0: it stays)
  std::vector<Index<D>> cell;      // per moving node: its parametric cell
  std::vector<double> edge_floor;  // per node: kMinEdgeKept of its shortest edge at the step's start
  std::vector<double> cell_b;      // per moving node: b of its cell barrier for the current patch
  double shortest = std::numeric_limits<double>::infinity();  // the mesh's shortest edge at the step's start
  double barrier = 0;           // per patch: the worst element's largest corner term at its start
  double parametric_bound = 0;  // per patch: its lowest parametric corner at its start
  // Per element, set when a patch starts: the grid cell whose interior holds its physical centroid (-1: none),
  // and whether its parametric centroid lies in its original cell's closed box. Each stays so (claim C6, and the
  // elements per cell that `pillowref check` counts by centroid).
  std::vector<std::int64_t> home;
  std::vector<char> parametric_home;
  struct Start {
    std::array<double, kEdges> b;
    double centroid_b;                   // b of the barrier on the physical centroid's depth in its home cell
    std::array<double, 2> centre_floor;  // physical, parametric
    LinearisedCellDepth<D> linear;       // about the centroid, in its home cell
  };
  std::vector<Start> start;
  std::vector<ElementId> patch;              // the current patch's elements, as `begin` was given them (slot order)
  std::vector<Point<D>> gradient_x;          // per node: the objective's gradient with respect to its physical position
  std::vector<std::int32_t> first_variable;  // per node: its first variable in gradient(), or -1
  std::vector<Eigen::Matrix<double, D, D>> tangents;  // per node with variables: the grid map's tangents, transposed

  explicit PlacementPatchProblem(Mesh<D>& m)
      : mesh(m), grid(m.grid()), grid_nodes(m.original_node_count()), parametric_too(!m.grid().uniform()) {
    const auto nodes = static_cast<std::size_t>(mesh.node_count());
    u.resize(nodes);
    x.resize(nodes);
    free.assign(nodes, 0);
    cell.resize(nodes);
    cell_b.assign(nodes, 0);
    edge_floor.assign(nodes, std::numeric_limits<double>::infinity());
    home.assign(static_cast<std::size_t>(mesh.element_count()), -1);
    parametric_home.assign(static_cast<std::size_t>(mesh.element_count()), 0);
    gradient_x.assign(nodes, Point<D>::Zero());
    first_variable.assign(nodes, -1);
    tangents.resize(nodes);
    for (NodeId n = 0; n < mesh.node_count(); ++n) {
      u[n] = mesh.param(n);
      x[n] = mesh.x(n);
      if (n < grid_nodes) continue;
      for (int a = 0; a < D; ++a) {
        cell[n][a] = static_cast<int>(std::floor(u[n][a]));
        if (u[n][a] != cell[n][a]) free[n] |= 1u << a;
      }
    }
    for (ElementId e = 0; e < mesh.element_count(); ++e) {
      const auto& v = mesh.element(e);
      Cube<D>::for_each_edge([&](int, int c, int k) {
        const double l = (x[v[k]] - x[v[c]]).norm();
        shortest = std::min(shortest, l);
        edge_floor[v[c]] = std::min(edge_floor[v[c]], l);
        edge_floor[v[k]] = std::min(edge_floor[v[k]], l);
      });
    }
    for (double& f : edge_floor) f *= kMinEdgeKept;
  }

  int element_count() const { return mesh.element_count(); }
  int node_count() const { return mesh.node_count(); }
  const auto& nodes_of(ElementId e) const { return mesh.element(e); }
  const auto& elements_of(NodeId n) const { return mesh.elements_of_node(n); }
  bool movable(NodeId n) const { return free[static_cast<std::size_t>(n)] != 0; }
  CornerPoints<D> corners(const std::vector<Point<D>>& at, ElementId e) const {
    CornerPoints<D> c;
    const auto& v = mesh.element(e);
    for (int k = 0; k < Cube<D>::corners; ++k) c[k] = at[v[k]];
    return c;
  }
  /// The lowest physical scaled corner Jacobian; +inf for an element no node of which moves.
  double quality(ElementId e) const {
    const auto& v = mesh.element(e);
    if (std::none_of(v.begin(), v.end(), [&](NodeId n) { return movable(n); }))
      return std::numeric_limits<double>::infinity();
    return scaled_jacobian<D>(corners(x, e));
  }
  void add_variables(NodeId n, std::vector<PatchVariable>& out) const {
    double scale = std::numeric_limits<double>::infinity();  // the shortest parametric edge at n
    for (ElementId e : mesh.elements_of_node(n)) {
      const auto& v = mesh.element(e);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
      for (int d = 0; d < D; ++d) scale = std::min(scale, (u[v[Cube<D>::neighbour(k, d)]] - u[n]).norm());
    }
    if (!(scale > 0) || !std::isfinite(scale)) return;
    for (int a = 0; a < D; ++a)
      if (free[static_cast<std::size_t>(n)] >> a & 1) out.push_back({n, a, u[n][a], scale});
  }
  double& coordinate(const PatchVariable& v) { return u[v.node][v.axis]; }
  void moved(NodeId n) { x[n] = grid.map(u[n]); }
  double edge_ratio(const CornerPoints<D>& at, const typename Mesh<D>::Corners& v, int c, int k) const {
    return edge_ratio((at[k] - at[c]).norm(), v, c, k);
  }
  /// The same with the edge's length given (edge_lengths: the same value, bit for bit).
  double edge_ratio(double length, const typename Mesh<D>::Corners& v, int c, int k) const {
    return length / std::max({edge_floor[v[c]], edge_floor[v[k]], shortest});
  }
  /// Node n's depth in its parametric cell along the axes it moves along.
  double cell_depth(NodeId n) const {
    double depth = std::numeric_limits<double>::infinity();
    for (int a = 0; a < D; ++a)
      if (free[static_cast<std::size_t>(n)] >> a & 1)
        depth = std::min({depth, u[n][a] - cell[n][a], cell[n][a] + 1 - u[n][a]});
    return depth;
  }
  static Point<D> centroid(const CornerPoints<D>& at) {
    Point<D> m = Point<D>::Zero();
    for (const Point<D>& p : at) m += p / Cube<D>::corners;
    return m;
  }
  bool in_cell_box(const Point<D>& m, std::int64_t id) const {
    const Index<D> c = grid.cell_index(id);
    for (int d = 0; d < D; ++d)
      if (!(m[d] >= c[d] && m[d] <= c[d] + 1)) return false;
    return true;
  }
  /// The cell, of element e's original cell and its neighbours, whose interior holds physical point m; -1: none.
  std::int64_t cell_holding(ElementId e, const Point<D>& m) const {
    const Index<D> c = grid.cell_index(mesh.info(e).cell);
    constexpr int kNeighbourhood = D == 2 ? 9 : 27;  // 3^D
    for (int k = 0; k < kNeighbourhood; ++k) {
      Index<D> n = c;
      bool inside = true;
      for (int d = 0, r = k; d < D; ++d, r /= 3) {
        n[d] += (r % 3 + 1) % 3 - 1;  // 0 first, then +1, -1
        inside = inside && n[d] >= 0 && n[d] < grid.extent(d);
      }
      if (!inside) continue;
      const std::int64_t id = grid.cell_id(n);
      if (depth_in_grid_cell(grid, m, id) > 0) return id;
    }
    return -1;
  }
  /// True when element e's centroids are where the patch's start had them (home, parametric_home).
  bool centroids_kept(ElementId e) const {
    const auto i = static_cast<std::size_t>(e);
    if (parametric_home[i] && !in_cell_box(centroid(corners(u, e)), mesh.info(e).cell)) return false;
    return home[i] < 0 || depth_in_grid_cell(grid, centroid(corners(x, e)), home[i]) > 0;
  }
  static double lowest_corner(const CornerPoints<D>& at) { return scaled_jacobian<D>(at); }
  static double centre(const CornerPoints<D>& at) { return scaled_determinant<D>(centre_jacobian<D>(at)); }
  void begin(const std::vector<ElementId>& elements, ElementId worst) {
    const double inf = std::numeric_limits<double>::infinity();
    start.resize(elements.size());
    patch = elements;
    double bound = inf;
    parametric_bound = inf;
    for (ElementId e : elements) {
      bound = std::min(bound, lowest_corner(corners(x, e)));
      if (parametric_too) parametric_bound = std::min(parametric_bound, lowest_corner(corners(u, e)));
    }
    parametric_bound = std::min(parametric_bound, kParametricFloor);
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const ElementId e = elements[i];
      const auto& v = mesh.element(e);
      const CornerPoints<D> xe = corners(x, e);
      Cube<D>::for_each_edge([&](int j, int c, int k) {
        start[i].b[static_cast<std::size_t>(j)] = std::min(2.0, edge_ratio(xe, v, c, k));
      });
      start[i].centre_floor = {std::min(bound, centre(xe)),
                               parametric_too ? std::min(parametric_bound, centre(corners(u, e))) : -inf};
      const std::int64_t h = cell_holding(e, centroid(xe));
      home[static_cast<std::size_t>(e)] = h;
      start[i].linear = h >= 0 ? LinearisedCellDepth<D>(grid, h, centroid(xe)) : LinearisedCellDepth<D>();
      start[i].centroid_b = h >= 0 ? std::min(kParametricCellBarrier, depth_in_grid_cell(grid, centroid(xe), h)) : 0;
      parametric_home[static_cast<std::size_t>(e)] = in_cell_box(centroid(corners(u, e)), mesh.info(e).cell);
      for (NodeId n : v)
        if (movable(n)) cell_b[static_cast<std::size_t>(n)] = std::min(kParametricCellBarrier, cell_depth(n));
    }
    barrier = 0;
    const CornerPoints<D> xw = corners(x, worst);
    for (int c = 0; c < Cube<D>::corners; ++c) barrier = std::max(barrier, term(scaled_corner_jacobian<D>(xw, c)));
  }
  static double term(double q) {
    const double r = inverse_power(q);
    return r * r;
  }
  static double term_slope(double q) { return -16 * term(q) / q; }
  /// The cell barrier's axis at n: the free axis nearest a face of n's parametric cell, and +1 when that face
  /// is the lower one (depth u - cell), -1 when the upper (cell + 1 - u); cell_depth is its depth.
  std::pair<int, double> cell_depth_axis(NodeId n) const {
    double depth = std::numeric_limits<double>::infinity(), sign = 0;
    int axis = 0;
    for (int a = 0; a < D; ++a)
      if (free[static_cast<std::size_t>(n)] >> a & 1) {
        if (u[n][a] - cell[n][a] < depth) depth = u[n][a] - cell[n][a], axis = a, sign = 1;
        if (cell[n][a] + 1 - u[n][a] < depth) depth = cell[n][a] + 1 - u[n][a], axis = a, sign = -1;
      }
    return {axis, sign};
  }
  /// Adds the gradient of element slot's element_sum terms, with respect to its corner points, to `out`
  /// (element_sum's physical terms, differentiated: corners, centre, edge barriers and the centroid's barrier,
  /// whose depth is differentiated by its linearisation about the patch's start).
  void add_element_gradient(std::size_t slot, CornerPoints<D>& out) const {
    const ElementId e = patch[slot];
    const Start& s = start[slot];
    const CornerPoints<D> xe = corners(x, e);
    const EdgeLengths<D> lengths = edge_lengths<D>(xe);  // each edge's square root once for its two corners
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(xe, c);
      const Eigen::Matrix<double, D, 1> columns = corner_column_lengths<D>(lengths, c);
      const double q = scaled_determinant<D>(a, columns);
      add_corner_jacobian_gradient<D>(c, scaled_determinant_gradient<D>(a, q, columns), term_slope(q), out);
    }
    if constexpr (D == 3) {
      const Eigen::Matrix<double, D, D> a = centre_jacobian<D>(xe);
      const double q = scaled_determinant<D>(a);
      add_centre_jacobian_gradient<D>(scaled_determinant_gradient<D>(a, q), term_slope(q), out);
    }
    const auto& v = mesh.element(e);
    Cube<D>::for_each_edge([&](int j, int c, int k) {
      const Point<D> edge = xe[k] - xe[c];
      const double length = lengths[static_cast<std::size_t>(j)];
      const double floor = std::max({edge_floor[v[c]], edge_floor[v[k]], shortest});
      const double slope = patch_barrier_slope(length / floor, 1, s.b[static_cast<std::size_t>(j)], barrier);
      if (slope == 0) return;
      const Point<D> d = slope / (length * floor) * edge;
      out[k] += d;
      out[c] -= d;
    });
    if (const std::int64_t h = home[static_cast<std::size_t>(e)]; h >= 0) {
      const Point<D> m = centroid(xe);
      double depth = s.linear(m);
      if (!(depth >= 2 * kParametricCellBarrier)) depth = depth_in_grid_cell(grid, m, h);
      const double slope = patch_barrier_slope(depth, 0, s.centroid_b, barrier);
      if (slope != 0) {
        const Point<D> d = slope / Cube<D>::corners * s.linear.gradient(m);
        for (Point<D>& o : out) o += d;
      }
    }
  }
  /// Calls visit(space, slack, d) for each wall of element slot (a constraint element_sum makes +inf: physical
  /// corners above 0, parametric corners at least parametric_bound, centres at least their floors, edges at
  /// least their floors) whose slack is below kPatchWallReach; d is the wall's gradient with respect to the
  /// element's corner points in `space` (0: physical, 1: parametric).
  template <class Visit>
  void for_each_near_wall(std::size_t slot, Visit&& visit) const {
    const ElementId e = patch[slot];
    for (int space = 0; space < (parametric_too ? 2 : 1); ++space) {
      const CornerPoints<D> at = corners(space ? u : x, e);
      auto wall = [&](int c, double floor) {  // corner c's (the centre's for c < 0)
        const Eigen::Matrix<double, D, D> a = c < 0 ? centre_jacobian<D>(at) : corner_jacobian<D>(at, c);
        const double q = scaled_determinant<D>(a);
        if (!(q - floor < kPatchWallReach)) return;
        CornerPoints<D> d;
        d.fill(Point<D>::Zero());
        if (c < 0)
          add_centre_jacobian_gradient<D>(scaled_determinant_gradient<D>(a, q), 1.0, d);
        else
          add_corner_jacobian_gradient<D>(c, scaled_determinant_gradient<D>(a, q), 1.0, d);
        visit(space, q - floor, d);
      };
      for (int c = 0; c < Cube<D>::corners; ++c) wall(c, space ? parametric_bound : 0.0);
      if constexpr (D == 3) wall(-1, start[slot].centre_floor[static_cast<std::size_t>(space)]);
    }
    const CornerPoints<D> xe = corners(x, e);
    const auto& v = mesh.element(e);
    Cube<D>::for_each_edge([&](int, int c, int k) {
      const double r = edge_ratio(xe, v, c, k);
      if (!(r - 1 < kPatchWallReach)) return;
      CornerPoints<D> d;
      d.fill(Point<D>::Zero());
      const Point<D> edge = xe[k] - xe[c];
      d[k] = r / edge.squaredNorm() * edge;  // d r / d x_k
      d[c] = -d[k];
      visit(0, r - 1, d);
    });
  }
  /// The objective's gradient (worst_patch_descent.hpp): the elements' terms by add_element_gradient, carried
  /// to the parametric variables through the grid's map (x = map(u)), and the nodes' cell barriers. As the
  /// step's finite differences do, a variable whose step of kPatchDifferenceStep (in its scale) would cross a
  /// wall, by the wall's linearisation, gets slope 0: the descent slides along the walls its start touches
  /// (the mesh's shortest edge, a centre at its floor) instead of stopping at them.
  void gradient(const std::vector<PatchVariable>& vars, Eigen::VectorXd& g) {
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (i == 0 || vars[i - 1].node != vars[i].node) {
        first_variable[vars[i].node] = static_cast<std::int32_t>(i);
        tangents[vars[i].node] = grid.map_tangents(u[vars[i].node]).transpose();
      }
    std::vector<char> blocked(vars.size(), 0);
    for (std::size_t slot = 0; slot < patch.size(); ++slot) {
      CornerPoints<D> d;
      d.fill(Point<D>::Zero());
      add_element_gradient(slot, d);
      const auto& v = mesh.element(patch[slot]);
      for (int k = 0; k < Cube<D>::corners; ++k) gradient_x[v[k]] += d[k];
      for_each_near_wall(slot, [&](int space, double slack, const CornerPoints<D>& wall) {
        for (int k = 0; k < Cube<D>::corners; ++k) {
          const NodeId n = v[k];
          if (first_variable[n] < 0) continue;
          const Point<D> du = space ? wall[k] : Point<D>(tangents[n] * wall[k]);
          for (auto i = static_cast<std::size_t>(first_variable[n]); i < vars.size() && vars[i].node == n; ++i)
            if (kPatchDifferenceStep * std::abs(vars[i].scale * du[vars[i].axis]) > slack) blocked[i] = 1;
        }
      });
    }
    for (std::size_t i = 0; i < vars.size();) {
      const NodeId n = vars[i].node;
      Point<D> gu = tangents[n] * gradient_x[n];
      const auto [axis, sign] = cell_depth_axis(n);
      gu[axis] += sign * patch_barrier_slope(cell_depth(n), 0, cell_b[static_cast<std::size_t>(n)], barrier);
      for (; i < vars.size() && vars[i].node == n; ++i)
        g[static_cast<Eigen::Index>(i)] = blocked[i] ? 0.0 : vars[i].scale * gu[vars[i].axis];
    }
    for (ElementId e : patch)
      for (NodeId n : mesh.element(e)) gradient_x[n].setZero(), first_variable[n] = -1;
  }
  double element_sum(ElementId e, std::size_t slot, double& low, bool exact) const {
    const double inf = std::numeric_limits<double>::infinity();
    const Start& s = start[slot];
    if (exact && parametric_home[static_cast<std::size_t>(e)] &&
        !in_cell_box(centroid(corners(u, e)), mesh.info(e).cell))
      return inf;
    double sum = 0;
    low = inf;
    EdgeLengths<D> physical_lengths{};
    for (int space = 0; space < (parametric_too ? 2 : 1); ++space) {
      const CornerPoints<D> at = corners(space ? u : x, e);
      const EdgeLengths<D> lengths = edge_lengths<D>(at);  // each edge's square root once for its two corners
      if (!space) physical_lengths = lengths;
      for (int c = 0; c < Cube<D>::corners; ++c) {
        const double q = scaled_corner_jacobian<D>(at, c, lengths);
        if (!(q > 0) || (space && !(q >= parametric_bound))) return inf;
        if (!space) low = std::min(low, q);
        if (!space) sum += term(q);
      }
      if constexpr (D == 3) {
        const double q = centre(at);
        if (!(q > 0) || !(q >= s.centre_floor[static_cast<std::size_t>(space)])) return inf;
        if (!space) sum += term(q);
      }
    }
    const CornerPoints<D> xe = corners(x, e);
    const auto& v = mesh.element(e);
    Cube<D>::for_each_edge([&](int j, int c, int k) {
      sum += patch_barrier(edge_ratio(physical_lengths[static_cast<std::size_t>(j)], v, c, k), 1,
                           s.b[static_cast<std::size_t>(j)], barrier);
    });
    if (const std::int64_t h = home[static_cast<std::size_t>(e)]; h >= 0) {
      // Linearised away from the cell's faces (twice the barrier's reach deep), where the barrier is 0.
      const Point<D> m = centroid(xe);
      double depth = s.linear(m);
      if (!(depth >= 2 * kParametricCellBarrier)) depth = depth_in_grid_cell(grid, m, h);
      sum += patch_barrier(depth, 0, s.centroid_b, barrier);
    }
    return sum;
  }
  double node_sum(NodeId n, bool) const {
    return patch_barrier(cell_depth(n), 0, cell_b[static_cast<std::size_t>(n)], barrier);
  }
  /// Exactly: n inside its parametric cell, every edge at it at least its floor, every element's centroids kept.
  bool kept(NodeId n) const {
    for (int a = 0; a < D; ++a)
      if (free[static_cast<std::size_t>(n)] >> a & 1 && std::floor(u[n][a]) != cell[n][a]) return false;
    for (ElementId e : mesh.elements_of_node(n)) {
      const auto& v = mesh.element(e);
      const CornerPoints<D> xe = corners(x, e);
      bool ok = true;
      Cube<D>::for_each_edge([&](int, int c, int k) { ok = ok && edge_ratio(xe, v, c, k) >= 1; });
      if (!ok || !centroids_kept(e)) return false;
    }
    return true;
  }
};

}  // namespace detail

template <int D>
int place_worst_patches(Mesh<D>& mesh) {
  detail::PlacementPatchProblem<D> problem(mesh);
  WorstPatchOptions o;
  o.rings = kPlacementPatchRings;
  o.rounds = kPlacementPatchRounds;
  o.iterations = kPlacementPatchIterations;
  o.gain = kPlacementPatchGain;
  o.enough = kPlacementPatchEnough;
  const int improved = descend_worst_patches(problem, o);
  for (NodeId n = problem.grid_nodes; n < mesh.node_count(); ++n)
    if (problem.u[n] != mesh.param(n)) mesh.place(n, problem.u[n]);
  return improved;
}

}  // namespace pillow
