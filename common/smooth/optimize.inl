#pragma once
/// @file optimize.inl
/// Body of optimize_smooth() (optimize.hpp).

#include <atomic>

#include "../numerics/conflict_order.hpp"
#include "optimize.hpp"
#include "settled_nodes.hpp"
#include "worst_patch.hpp"

namespace pillow {

template <int D>
int optimize_smooth(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  const double inf = std::numeric_limits<double>::infinity();
  int sweep = 0;
  LocalMinimizerOptions lm;
  lm.iterations = 2;
  auto term = [&opt](const Eigen::Matrix<double, D, D>& a, double q) { return smoothing_term<D>(opt.objective, a, q); };
  auto term_gradient = [&opt](const Eigen::Matrix<double, D, D>& a, Eigen::Matrix<double, D, D>& dt) {
    return smoothing_term_gradient<D>(opt.objective, a, dt);
  };
  std::vector<KeptHessian<D>> hessians(static_cast<std::size_t>(p.node_count()));  // per node, from sweep to sweep
  SettledNodes<D> settled(p);  // left alone, and nothing at them moved since
  // A node's turn reads the positions of its elements' nodes and writes its own (and its neighbours' settled
  // flags): two movable nodes of one element conflict, and run in the sweep's order; the others may run at once.
  const int threads = std::max(1, opt.threads);
  auto movable = [&](NodeId n) { return p.free[static_cast<std::size_t>(n)] || p.slide[static_cast<std::size_t>(n)]; };
  const ConflictGraph conflicts(p.node_count(), [&](NodeId n, std::vector<std::int32_t>& out) {
    if (threads == 1 || !movable(n)) return;
    for (ElementId e : p.elements_of(n))
      for (NodeId m : p.mesh->element(e))
        if (movable(m)) out.push_back(m);
  });
  // The sum of the objective's terms over a node star's moving corners and (hexes) centres at the current
  // positions, +inf where one of them is not positive; `low` becomes the moving corners' minimum scaled
  // Jacobian (NodeStar::moving_min).
  auto star_sum = [&](const NodeStar<D>& star, double& low) {
    double sum = 0;
    low = inf;
    star.for_each_moving_scaled(p, [&](const Eigen::Matrix<double, D, D>& a, double q) {
      low = std::isnan(q) ? -inf : std::min(low, q);
      sum += q > 0 ? term(a, q) : inf;
      return true;
    });
    // The hexes' centres (as Verdict, VTK and Cubit measure them) count in the objective beside the corners
    // and must stay positive; the acceptance bound is the corners' alone.
    star.for_each_centre(p, [&](const Eigen::Matrix<double, D, D>& a) {
      const double q = scaled_determinant<D>(a);
      sum += q > 0 ? term(a, q) : inf;
      return true;
    });
    return sum;
  };
  std::vector<double> minima, tails;  // mesh minimum and low-tail mean at the start of each sweep
  for (; sweep < opt.iterations; ++sweep) {
    const std::pair<double, double> quality = p.min_and_low_tail(kOptimizeTail);
    const double m0 = quality.first, t0 = quality.second;  // no structured binding: clang 14 and lambdas
    // Stop when neither the minimum nor the low tail rose by the tolerance
    // over the last kOptimizePatience sweeps (the minimum alone can stall on
    // one element while the others below it still improve).
    if (minima.size() >= kOptimizePatience && m0 - minima[minima.size() - kOptimizePatience] < opt.tolerance &&
        t0 - tails[tails.size() - kOptimizePatience] < opt.tolerance)
      break;
    minima.push_back(m0);
    tails.push_back(t0);
    std::atomic<int> moved = 0;
    // One node's turn of the sweep (Gauss-Seidel: it sees every move made before it in the sweep's order).
    auto visit = [&](NodeId n) {
      const unsigned free = p.free[static_cast<std::size_t>(n)], slide = p.slide[static_cast<std::size_t>(n)];
      if ((!free && !slide) || settled.settled(n)) return;
      const NodeStar<D> star(p, n);
      double low = inf;
      const double sum0 = star_sum(star, low);  // the objective's sum where the node is
      // The node's local minimum, min(the fixed corners' floor, low), matters only where it could reach
      // kOptimizeEnough; below it the bound is min(low, m0) alone, since no corner is below m0 during a sweep
      // (every move keeps its moving corners at least the bound).
      const double before = low >= kOptimizeEnough ? std::min(low, star.fixed_floor(p)) : low;
      const double scale = slide ? p.shortest_parametric_edge(n) : p.shortest_edge(n);
      if (before >= kOptimizeEnough) settled.settle(n);
      if (before >= kOptimizeEnough || !(scale > 0)) return;
      const double bound = std::min(before, m0);
      auto objective = [&](const Point<D>& x) {
        p.x[n] = x;
        // The edge and centroid rules first, so that a move they refuse costs no Jacobian.
        if (!p.edges_long_enough(n) || !p.centroids_kept(n)) return inf;
        double moving_low = inf;
        const double sum = star_sum(star, moving_low);
        return moving_low >= bound ? sum : inf;
      };
      // A sliding node moves in parametric space within its facet of the original boundary, its position the
      // grid's map of its parameters (smoothing_problem.hpp); every other node in physical space.
      const Point<D> old = p.x[n];
      const StructuredGrid<D>& grid = p.mesh->grid();
      auto at = [&](const Point<D>& v) {
        if (!slide) return objective(v);
        return p.in_own_facet(n, v) ? objective(grid.map(v)) : inf;
      };
      const Point<D> start = slide ? p.u[n] : old;
      // Where the node is free, the sum above is f's at the start (a sliding node starts at the grid's map of
      // its parameters instead).
      const double f0 = slide ? at(start) : p.edges_long_enough(n) && p.centroids_kept(n) ? sum0 : inf;
      if (!std::isfinite(f0)) {
        p.x[n] = old;
        return;
      }
      // The objective's gradient (its finite part: the constraints are f's alone), through the grid's map for a
      // sliding node.
      auto gradient = [&](const Point<D>& v, Eigen::Matrix<double, D, 1>& g) {
        p.x[n] = slide ? grid.map(v) : v;
        const std::optional<Point<D>> gx = star.gradient(p, term_gradient);
        if (!gx) return false;
        g = slide ? Point<D>(grid.map_tangents(v).transpose() * *gx) : *gx;
        return true;
      };
      const LocalMinimum<D> best = minimize_locally_by_gradient<D>(start, f0, slide ? slide : free, scale, at, gradient,
                                                                   lm, &hessians[static_cast<std::size_t>(n)]);
      if (slide) p.u[n] = best.p;
      p.x[n] = !slide ? best.p : best.moved ? grid.map(best.p) : old;
      if (best.moved) {
        moved.fetch_add(1, std::memory_order_relaxed);
        settled.moved(n);
        p.touch(n);  // its own byte: no two threads write one
      }
    };
    run_in_conflict_order(conflicts, threads, visit);
    if (moved.load() == 0) {
      ++sweep;
      break;
    }
  }
  optimize_worst_patches(p, opt);
  return sweep;
}

}  // namespace pillow
