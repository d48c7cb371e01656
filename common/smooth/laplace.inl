#pragma once
/// @file laplace.inl
/// Body of laplace_smooth() (laplace.hpp).

#include "laplace.hpp"

namespace pillow {

template <int D>
int laplace_smooth(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  int sweep = 0;
  std::vector<NodeId> neighbours;
  for (; sweep < opt.iterations; ++sweep) {
    const double m0 = p.global_min();
    double largest_move = 0, scale_sum = 0;
    int counted = 0;
    for (NodeId n = 0; n < p.node_count(); ++n) {
      const unsigned free = p.free[static_cast<std::size_t>(n)];
      if (!free) continue;
      neighbours.clear();
      for (ElementId e : p.elements_of(n)) {
        const auto& v = p.mesh->element(e);
        const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
        for (int d = 0; d < D; ++d) neighbours.push_back(v[Cube<D>::neighbour(k, d)]);
      }
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      Point<D> target = Point<D>::Zero();
      double weight = 0;
      for (NodeId j : neighbours) {
        const double w = (p.x[j] - p.x[n]).norm();
        target += w * p.x[j];
        weight += w;
      }
      if (!(weight > 0)) continue;
      target /= weight;
      const Point<D> old = p.x[n];
      Point<D> step = target - old;
      for (int a = 0; a < D; ++a)
        if (!(free >> a & 1)) step[a] = 0;
      scale_sum += weight / static_cast<double>(neighbours.size());  // the node's mean edge length
      ++counted;
      const NodeStar<D> star(p, n);
      const double floor = star.fixed_floor(p);  // the node's move leaves it as it is
      const double before = std::min(floor, star.moving_min(p));
      const double bound = std::min(before, m0);
      bool moved = false;
      for (double t : {1.0, 0.5, 0.25}) {
        p.x[n] = old + t * step;
        const double q = std::min(floor, star.moving_min(p));
        if (q >= bound && q > 0 && p.edges_long_enough(n) && p.centroids_kept(n)) {
          largest_move = std::max(largest_move, t * step.norm());
          moved = true;
          p.touch(n);
          break;
        }
      }
      if (!moved) p.x[n] = old;
    }
    if (largest_move <= opt.tolerance * (counted ? scale_sum / counted : 0)) {
      ++sweep;
      break;
    }
  }
  return sweep;
}

}  // namespace pillow
