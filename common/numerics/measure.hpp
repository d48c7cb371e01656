#pragma once
/// @file measure.hpp
/// Exact area (D = 2) or volume (D = 3) of a multilinear element: the integral
/// of det J over the reference cube. det J of a multilinear map has degree at
/// most D-1 in each reference coordinate, so Gauss–Legendre with two points
/// per axis (exact to degree 3) integrates it exactly. Shared facets of a
/// conformal mesh are the same multilinear patch from both sides, so the
/// measures of a conformal mesh add up to the measure of the domain (claim 6).

#include <Eigen/Dense>
#include <cmath>

#include "corner_jacobian.hpp"

namespace pillow {

/// Jacobian of the multilinear map of corner points x at reference point u.
template <int D>
Eigen::Matrix<double, D, D> multilinear_jacobian(const CornerPoints<D>& x, const Point<D>& u) {
  Eigen::Matrix<double, D, D> j = Eigen::Matrix<double, D, D>::Zero();
  for (int c = 0; c < Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d) {
      double w = Cube<D>::coordinate(c, d) ? 1.0 : -1.0;
      for (int e = 0; e < D; ++e)
        if (e != d) w *= Cube<D>::coordinate(c, e) ? u[e] : 1 - u[e];
      j.col(d) += w * x[c];
    }
  return j;
}

/// @param x0  the corners; the measure is computed relative to corner 0, so
///            that coordinates far from the origin lose no precision.
template <int D>
double element_measure(const CornerPoints<D>& x0) {
  CornerPoints<D> x;
  for (int c = 0; c < Cube<D>::corners; ++c) x[c] = x0[c] - x0[0];
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (int q = 0; q < Cube<D>::corners; ++q) {  // the 2^D Gauss points, weight 1/2^D each
    Point<D> u;
    for (int d = 0; d < D; ++d) u[d] = g[Cube<D>::coordinate(q, d)];
    v += multilinear_jacobian<D>(x, u).determinant();
  }
  return v / Cube<D>::corners;
}

}  // namespace pillow
