#pragma once
/// @file metrics.inl
/// Body of element_metrics() (metrics.hpp).

#include "metrics.hpp"

namespace pillow {

template <int D>
ElementMetrics element_metrics(const CornerPoints<D>& x) {
  ElementMetrics m;
  const double inf = std::numeric_limits<double>::infinity();
  m.scaled_jacobian = inf;
  m.jacobian = inf;
  m.shape = inf;
  m.condition = 0;
  for (int c = 0; c < Cube<D>::corners; ++c) {
    const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(x, c);
    m.scaled_jacobian = std::min(m.scaled_jacobian, scaled_determinant<D>(a));
    m.jacobian = std::min(m.jacobian, a.determinant());
    m.shape = std::min(m.shape, corner_mean_ratio<D>(a));
    m.condition = std::max(m.condition, corner_condition<D>(a));
  }
  m.verdict_scaled_jacobian = m.scaled_jacobian;
  if constexpr (D == 3) {
    const Eigen::Matrix<double, D, D> a = centre_jacobian<D>(x);
    m.verdict_scaled_jacobian = std::min(m.verdict_scaled_jacobian, scaled_determinant<D>(a));
    m.jacobian = std::min(m.jacobian, a.determinant());
  }
  return m;
}

}  // namespace pillow
