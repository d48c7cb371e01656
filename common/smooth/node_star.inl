#pragma once
/// @file node_star.inl
/// Bodies of node_star.hpp (instantiated in the layer's per-dimension .cpp).

#include "node_star.hpp"

namespace pillow {

template <int D>
NodeStar<D>::NodeStar(const SmoothingProblem<D>& p, NodeId n) : node(n) {
  for (ElementId e : p.elements_of(n)) {
    const auto& v = p.mesh->element(e);
    corners.emplace_back(e, static_cast<int>(std::find(v.begin(), v.end(), n) - v.begin()));
  }
}

template <int D>
double NodeStar<D>::fixed_floor(const SmoothingProblem<D>& p) const {
  double q = std::numeric_limits<double>::infinity();
  for (const auto& [e, k] : corners) {
    const CornerPoints<D> x = p.corners(e);
    for (int c = 0; c < Cube<D>::corners; ++c)
      if (const unsigned diff = static_cast<unsigned>(c ^ k); (diff & (diff - 1)) != 0)
        q = std::min(q, scaled_corner_jacobian<D>(x, c));
  }
  return q;
}

template <int D>
double NodeStar<D>::moving_min(const SmoothingProblem<D>& p) const {
  double q = std::numeric_limits<double>::infinity();
  for_each_moving(p, [&](const Eigen::Matrix<double, D, D>& a) {
    const double s = scaled_determinant<D>(a);
    q = std::isnan(s) ? -std::numeric_limits<double>::infinity() : std::min(q, s);
    return true;
  });
  return q;
}

}  // namespace pillow
