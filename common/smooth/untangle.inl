#pragma once
/// @file untangle.inl
/// Body of untangle() (untangle.hpp).

#include "untangle.hpp"

namespace pillow {

template <int D>
int untangle(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  auto tangled_nodes = [&] {
    std::vector<NodeId> out;
    for (ElementId e = 0; e < p.mesh->element_count(); ++e)
      if (scaled_jacobian<D>(p.corners(e)) < kSmoothUntangleTarget)
        for (NodeId n : p.mesh->element(e))
          if (p.free[static_cast<std::size_t>(n)]) out.push_back(n);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  auto inverted = [&] {
    int k = 0;
    for (ElementId e = 0; e < p.mesh->element_count(); ++e) k += nonpositive_corners<D>(p.corners(e)) > 0;
    return k;
  };
  LocalMinimizerOptions lm;
  lm.iterations = 4;
  for (int sweep = 0; sweep < opt.untangle_iterations && inverted() > 0; ++sweep) {
    const std::vector<NodeId> nodes = tangled_nodes();
    bool any = false;
    for (NodeId n : nodes) {
      const NodeStar<D> star(p, n);
      // Per moving corner, its quality before the move: a positive one must
      // stay positive.
      std::vector<double> start;
      star.for_each_moving(p, [&](const Eigen::Matrix<double, D, D>& a) {
        const double q = scaled_determinant<D>(a);
        start.push_back(std::isnan(q) ? -1.0 : q);
        return true;
      });
      auto objective = [&](const Point<D>& x) {
        p.x[n] = x;
        double sum = 0;
        std::size_t k = 0;
        bool ok = true;
        star.for_each_moving(p, [&](const Eigen::Matrix<double, D, D>& a) {
          const double s = scaled_determinant<D>(a);
          const double q = std::isnan(s) ? -1.0 : s;
          const double q0 = start[k++];
          if (q0 > 0 && q <= 0) return ok = false;
          const double gap = std::max(0.0, kSmoothUntangleTarget - q);
          sum += gap * gap;
          return true;
        });
        return ok && p.edges_long_enough(n) && p.centroids_kept(n) ? sum : std::numeric_limits<double>::infinity();
      };
      const Point<D> old = p.x[n];
      const double f0 = objective(old);
      const LocalMinimum<D> best =
          minimize_locally<D>(old, f0, p.free[static_cast<std::size_t>(n)], p.shortest_edge(n), objective, lm);
      p.x[n] = best.p;
      if (best.moved) p.touch(n);
      any = any || best.moved;
    }
    if (!any) break;
  }
  return inverted();
}

}  // namespace pillow
