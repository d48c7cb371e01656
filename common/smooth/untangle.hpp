#pragma once
/// @file untangle.hpp
/// Untangling (run before any smoother when a corner is not positive, e.g. on
/// an inverted input or a graded grid where placement could not keep C5,
/// proofs/jacobian.md): node by node, around the nodes of the elements with
/// a corner below kUntangleTarget, minimise Knupp's untangling function in a
/// smooth form, sum over the moving corners of max(0, beta - q)^2 with q the
/// scaled corner Jacobian and beta = kUntangleTarget (Knupp, "Hexahedral and
/// tetrahedral mesh untangling", Eng. Comput. 17 (2001): zero exactly when
/// every corner reaches beta). A move is taken only when it lowers that sum
/// and no positive corner around the node turns non-positive: untangling
/// never inverts a corner that was valid (a valid corner may lose quality on
/// the way; the smoother that follows works on that).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../numerics/local_minimizer.hpp"
#include "node_star.hpp"
#include "smooth_options.hpp"

namespace pillow {

/// Corners below this scaled Jacobian are tangled, for the untangler.
inline constexpr double kUntangleTarget = 0.05;

/// @return the number of elements still with a corner that is not positive.
template <int D>
int untangle(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  auto tangled_nodes = [&] {
    std::vector<NodeId> out;
    for (ElementId e = 0; e < p.mesh->element_count(); ++e)
      if (scaled_jacobian<D>(p.corners(e)) < kUntangleTarget)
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
          const double gap = std::max(0.0, kUntangleTarget - q);
          sum += gap * gap;
          return true;
        });
        return ok && p.edges_long_enough(n) && p.centroids_kept(n) ? sum : std::numeric_limits<double>::infinity();
      };
      const Point<D> old = p.x[n];
      const double f0 = objective(old);
      const LocalMinimum<D> best = minimize_locally<D>(old, f0, p.free[static_cast<std::size_t>(n)], p.shortest_edge(n), objective, lm);
      p.x[n] = best.p;
      any = any || best.moved;
    }
    if (!any) break;
  }
  return inverted();
}

}  // namespace pillow
