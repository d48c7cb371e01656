#pragma once
/// @file worst_patch.inl
/// Body of optimize_worst_patches() (worst_patch.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "worst_patch.hpp"

namespace pillow {

namespace detail {

/// One variable of a patch: axis `axis` of node `node` (physical, or parametric for a sliding node), in units
/// of `scale` from `origin`.
struct PatchVariable {
  NodeId node;
  int axis;
  double origin, scale;
};

/// The movable nodes within `rings` rings of element e (rings of elements: the nodes of e, then those of every
/// element at them, and so on), each once, in the order found.
template <int D>
std::vector<NodeId> patch_nodes(const SmoothingProblem<D>& p, ElementId e, int rings, std::vector<char>& seen) {
  std::vector<NodeId> all;
  for (NodeId n : p.mesh->element(e))
    if (!seen[static_cast<std::size_t>(n)]) {
      seen[static_cast<std::size_t>(n)] = 1;
      all.push_back(n);
    }
  for (std::size_t begin = 0, r = 0; r < static_cast<std::size_t>(rings); ++r) {
    const std::size_t end = all.size();
    for (std::size_t i = begin; i < end; ++i)
      for (ElementId f : p.elements_of(all[i]))
        for (NodeId m : p.mesh->element(f))
          if (!seen[static_cast<std::size_t>(m)]) {
            seen[static_cast<std::size_t>(m)] = 1;
            all.push_back(m);
          }
    begin = end;
  }
  std::vector<NodeId> movable;
  for (NodeId n : all) {
    seen[static_cast<std::size_t>(n)] = 0;
    if (p.free[static_cast<std::size_t>(n)] || p.slide[static_cast<std::size_t>(n)]) movable.push_back(n);
  }
  return movable;
}

}  // namespace detail

template <int D>
int optimize_worst_patches(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  const double inf = std::numeric_limits<double>::infinity();
  const Mesh<D>& mesh = *p.mesh;
  const StructuredGrid<D>& grid = mesh.grid();
  const auto count = static_cast<std::size_t>(mesh.element_count());
  std::vector<double> quality(count);  // per element: its minimum scaled corner Jacobian
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    quality[static_cast<std::size_t>(e)] = scaled_jacobian<D>(p.corners(e));
  std::vector<char> seen(static_cast<std::size_t>(p.node_count()), 0), failed(count, 0);
  std::vector<std::int32_t> slot(count, -1);  // per element: its place in the current patch's list, or -1
  constexpr int kEdges = D * Cube<D>::corners / 2;
  // Sum of the objective's terms over element e's corners and (3D) centre, +inf when one is not positive, plus
  // two barriers, each `barrier` times ((b - r) / (r - a))^2 where r is below b, +inf where it reaches a (so
  // +inf wherever SmoothingProblem::edges_long_enough or centroid_in_cell fails):
  //  - for each edge of e, r its length over its floor (SmoothingProblem::edge_floor), a = 1;
  //  - when e keeps its centroid in a home cell, r the centroid's depth in it, a = kCellMargin;
  // b the lesser of 2 (edges) or kCellBarrier (centroids) and r at the patch's start (`start`), so that no
  // barrier counts where the patch starts. They keep the minimiser's steps off the floors and the cell faces,
  // where the objective alone leads it and every step would then be refused.
  double barrier = 0;  // set per patch: the worst term at its start
  // Per element of the current patch, at the patch's start: b of each edge, then of its centroid; and for an
  // element with a home cell, the centroid, its reference coordinates in the cell, and the inverse of the
  // cell map's Jacobian there.
  struct Start {
    std::array<double, kEdges + 1> b;
    Point<D> centroid, reference;
    Eigen::Matrix<double, D, D> inverse;
  };
  std::vector<Start> start;
  auto barrier_term = [&](double r, double a, double b) {
    if (!(r > a)) return inf;
    if (r >= b) return 0.0;
    const double t = (b - r) / (r - a);
    return barrier * t * t;
  };
  // The centroid's depth in e's home cell (inf without one). Inverting the cell's map is most of the patch's
  // cost, so for the gradient (not `exact`), away from the cell's faces (at least twice kCellBarrier deep by the
  // map's linearisation at the start, where the barrier is 0), the linearisation gives it; the objective, which
  // accepts or refuses each step, always inverts the map.
  auto depth = [&](ElementId e, const Start* s, bool exact) {
    const std::int64_t home = p.home_cell[static_cast<std::size_t>(e)];
    if (home < 0) return inf;
    const Point<D> m = p.centroid(e);
    if (s && !exact) {
      const Point<D> u = s->reference + s->inverse * (m - s->centroid);
      const double linear = std::min(u.minCoeff(), 1 - u.maxCoeff());
      if (linear >= 2 * kCellBarrier) return linear;
    }
    return p.depth_in_cell(m, home);
  };
  // Visits (edge index, r) of element e's edges, each once (from its corner with x_d = 0), then (kEdges, depth).
  auto for_each_ratio = [&](ElementId e, const CornerPoints<D>& x, const Start* s, bool exact, auto&& visit) {
    const auto& v = mesh.element(e);
    int i = 0;
    for (int c = 0; c < Cube<D>::corners; ++c)
      for (int d = 0; d < D; ++d)
        if (!Cube<D>::coordinate(c, d)) {
          const int k = Cube<D>::neighbour(c, d);
          const double floor = std::max(p.edge_floor[v[c]], p.edge_floor[v[k]]);
          visit(i++, floor > 0 ? (x[k] - x[c]).norm() / floor : inf);
        }
    visit(kEdges, depth(e, s, exact));
  };
  // `low`: the least scaled corner Jacobian of e (the centre's is not part of the bound), when the sum is finite.
  auto element_sum = [&](ElementId e, double& low, bool exact) {
    const CornerPoints<D> x = p.corners(e);
    double sum = 0;
    low = inf;
    for (int c = -1; c < Cube<D>::corners; ++c) {
      if (c < 0 && D != 3) continue;
      const Eigen::Matrix<double, D, D> a = c < 0 ? centre_jacobian<D>(x) : corner_jacobian<D>(x, c);
      const double q = scaled_determinant<D>(a);
      if (!(q > 0)) return inf;
      if (c >= 0) low = std::min(low, q);
      sum += smoothing_term<D>(opt.objective, a, q);
    }
    const Start& s = start[static_cast<std::size_t>(slot[static_cast<std::size_t>(e)])];
    for_each_ratio(e, x, &s, exact,
                   [&](int i, double r) { sum += barrier_term(r, i < kEdges ? 1 : kCellMargin, s.b[i]); });
    return sum;
  };
  int improved = 0;
  for (int round = 0; round < kPatchRounds && count > 0; ++round) {
    const auto worst = static_cast<ElementId>(std::min_element(quality.begin(), quality.end()) - quality.begin());
    if (failed[static_cast<std::size_t>(worst)] || quality[static_cast<std::size_t>(worst)] >= kOptimizeEnough) break;
    const std::vector<NodeId> nodes = detail::patch_nodes(p, worst, kPatchRings, seen);
    std::vector<detail::PatchVariable> vars;
    std::vector<ElementId> elements;  // every element at a movable node of the patch
    for (NodeId n : nodes) {
      const auto i = static_cast<std::size_t>(n);
      const bool slide = p.slide[i] != 0;
      const double scale = slide ? p.shortest_parametric_edge(n) : p.shortest_edge(n);
      if (!(scale > 0)) continue;
      for (int a = 0; a < D; ++a)
        if ((slide ? p.slide[i] : p.free[i]) >> a & 1) vars.push_back({n, a, slide ? p.u[n][a] : p.x[n][a], scale});
      for (ElementId e : p.elements_of(n))
        if (slot[static_cast<std::size_t>(e)] < 0) {
          slot[static_cast<std::size_t>(e)] = static_cast<std::int32_t>(elements.size());
          elements.push_back(e);
        }
    }
    start.resize(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const ElementId e = elements[i];
      Start& s = start[i];
      for_each_ratio(e, p.corners(e), nullptr, true, [&](int k, double r) {
        s.b[static_cast<std::size_t>(k)] = std::min(r, k < kEdges ? 2.0 : kCellBarrier);
      });
      if (const std::int64_t home = p.home_cell[static_cast<std::size_t>(e)]; home >= 0) {
        const CornerPoints<D> cell = grid_cell_corners(grid, home);
        s.centroid = p.centroid(e);
        const std::optional<Point<D>> u =
            reference_coordinates<D>(cell, s.centroid, 1e-12 * (cell[Cube<D>::corners - 1] - cell[0]).norm());
        s.reference = u ? *u : Point<D>::Constant(-inf);  // no inverse: the linearisation never decides
        s.inverse = multilinear_jacobian<D>(cell, s.reference).inverse();
        if (!u || !s.inverse.allFinite()) s.reference = Point<D>::Constant(-inf);
      }
    }
    double bound = inf;  // the patch's minimum, which no accepted iterate lowers
    for (ElementId e : elements) bound = std::min(bound, quality[static_cast<std::size_t>(e)]);
    barrier = 0;
    const CornerPoints<D> xw = p.corners(worst);
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(xw, c);
      barrier = std::max(barrier, smoothing_term<D>(opt.objective, a, scaled_determinant<D>(a)));
    }
    // Puts the patch at z: each variable's value, then the sliding nodes' physical positions.
    auto put = [&](const Eigen::VectorXd& z) {
      for (std::size_t v = 0; v < vars.size(); ++v) {
        const auto& [n, a, origin, scale] = vars[v];
        (p.slide[static_cast<std::size_t>(n)] ? p.u[n] : p.x[n])[a] = origin + scale * z[static_cast<Eigen::Index>(v)];
      }
      for (NodeId n : nodes)
        if (p.slide[static_cast<std::size_t>(n)]) p.x[n] = grid.map(p.u[n]);
    };
    // The patch's objective at z: +inf where a sliding node leaves its facet, an element's sum is +inf (an
    // inverted corner or centre, an edge at its floor, a centroid at its home cell's face) or a corner falls
    // below `bound`.
    auto objective = [&](const Eigen::VectorXd& z) {
      put(z);
      for (NodeId n : nodes)
        if (p.slide[static_cast<std::size_t>(n)] && !p.in_own_facet(n, p.u[n])) return inf;
      double sum = 0, low = inf;
      for (ElementId e : elements) {
        sum += element_sum(e, low, true);
        if (!(low >= bound)) return inf;
      }
      return sum;
    };
    // One-sided finite differences, each over the elements at the variable's node only (no other term depends on
    // it): the descending side's slope, 0 where neither side descends or a side is not finite (a constraint is
    // active). One-sided, since the objective bends: a sliding node's position is the grid's map of its
    // parameters, which bends where the node crosses a grid line of its side, and a barrier starts where its
    // ratio reaches b; a central difference at a bend averages two slopes and may point uphill on both sides (on
    // random 10 % of the spherical shell, central differences for the nodes that do not slide stopped the first
    // patch at once: 0.332, against 0.379 one-sided). The variables of one node are consecutive.
    auto gradient = [&](const Eigen::VectorXd& z) {
      constexpr double h = 1e-7;
      put(z);
      Eigen::VectorXd g(z.size());
      for (std::size_t v = 0; v < vars.size();) {
        const NodeId n = vars[v].node;
        const bool slide = p.slide[static_cast<std::size_t>(n)] != 0;
        const Point<D> x0 = p.x[n];
        auto local = [&]() {
          if (slide) p.x[n] = grid.map(p.u[n]);
          double sum = 0, low = 0;
          for (ElementId e : p.elements_of(n)) sum += element_sum(e, low, false);
          return sum;
        };
        const double here = local();
        for (; v < vars.size() && vars[v].node == n; ++v) {
          double& value = (slide ? p.u[n] : p.x[n])[vars[v].axis];
          const double at = value, step = h * vars[v].scale;
          value = at + step;
          const double plus = local();
          value = at - step;
          const double minus = local();
          value = at;
          double slope = 0;
          if (std::isfinite(plus) && std::isfinite(minus)) {
            const double up = (plus - here) / h, down = (here - minus) / h;
            slope = up < 0 ? up : down > 0 ? down : 0;
          }
          g[static_cast<Eigen::Index>(v)] = slope;
        }
        p.x[n] = x0;
      }
      return g;
    };
    Eigen::VectorXd z = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(vars.size()));
    const double f0 = objective(z);
    LimitedMemoryBfgsOptions lo;
    lo.iterations = kPatchIterations;
    if (std::isfinite(f0)) minimize_limited_memory_bfgs(z, f0, objective, gradient, lo);
    put(z);  // the last accepted iterate (z = 0, where the patch was, when none)
    for (NodeId n : nodes)
      if (!p.centroids_kept(n) || !p.edges_long_enough(n)) {  // cannot happen (the objective is +inf there): no move
        z.setZero();
        put(z);
        break;
      }
    double after = inf;
    for (ElementId e : elements) {
      quality[static_cast<std::size_t>(e)] = scaled_jacobian<D>(p.corners(e));
      after = std::min(after, quality[static_cast<std::size_t>(e)]);
    }
    for (ElementId e : elements) slot[static_cast<std::size_t>(e)] = -1;
    if (after - bound >= kPatchGain)
      ++improved;
    else
      failed[static_cast<std::size_t>(worst)] = 1;
  }
  return improved;
}

}  // namespace pillow
