#pragma once
/// @file node_star.inl
/// Bodies of node_star.hpp (instantiated in the layer's per-dimension .cpp).

#include "node_star.hpp"

namespace pillow {

template <int D>
NodeStar<D>::NodeStar(const SmoothingProblem<D>& p, NodeId n) : node(n) {
  for (ElementId e : p.elements_of(n)) {
    const auto& v = p.mesh->element(e);
    const int k = static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin());
    corners.emplace_back(e, k);
    const CornerPoints<D> x = p.corners(e);
    for (int c = 0; c < Cube<D>::corners; ++c)
      if (const unsigned diff = static_cast<unsigned>(c ^ k); (diff & (diff - 1)) != 0)
        floor = std::min(floor, scaled_corner_jacobian<D>(x, c));
  }
}

template <int D>
double NodeStar<D>::local_min(const SmoothingProblem<D>& p) const {
  double q = floor;
  for_each_moving(p, [&](const Eigen::Matrix<double, D, D>& a) {
    const double s = scaled_determinant<D>(a);
    q = std::isnan(s) ? -std::numeric_limits<double>::infinity() : std::min(q, s);
    return true;
  });
  return q;
}

}  // namespace pillow
