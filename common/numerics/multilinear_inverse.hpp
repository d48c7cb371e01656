#pragma once
/// @file multilinear_inverse.hpp
/// Where a point sits in a multilinear element: the map of the reference
/// cube [0,1]^N onto 2^N corner points, and its inverse by Newton's method.
/// Shared by smoothing (an element's centroid stays in its original cell)
/// and the external checks (point location).

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <optional>

#include "measure.hpp"

namespace pillow {

/// The multilinear map of corner points x at reference point u in [0,1]^N.
template <int N, int D>
Point<D> multilinear_point(const std::array<Point<D>, (1 << N)>& x, const Eigen::Matrix<double, N, 1>& u) {
  Point<D> p = Point<D>::Zero();
  for (int c = 0; c < (1 << N); ++c) {
    double w = 1;
    for (int d = 0; d < N; ++d) w *= ((c >> d) & 1) ? u[d] : 1 - u[d];
    p += w * x[c];
  }
  return p;
}

/// Reference coordinates of p in the element x, when Newton's method finds
/// them (to `tol` in physical distance, or to a step below 1e-13 in reference
/// coordinates); nullopt when it does not converge, e.g. far outside or in an
/// inverted element. Computed relative to corner 0, so that coordinates far
/// from the origin (1e6 and more) lose no precision.
template <int D>
std::optional<Point<D>> reference_coordinates(const CornerPoints<D>& x0, const Point<D>& p0, double tol) {
  CornerPoints<D> x;
  for (int c = 0; c < Cube<D>::corners; ++c) x[c] = x0[c] - x0[0];
  const Point<D> p = p0 - x0[0];
  Point<D> u = Point<D>::Constant(0.5);
  for (int it = 0; it < 40; ++it) {
    const Point<D> r = multilinear_point<D, D>(x, u) - p;
    if (r.norm() <= tol) return u;
    const Eigen::Matrix<double, D, D> j = multilinear_jacobian<D>(x, u);
    if (!(std::abs(j.determinant()) > 0)) return std::nullopt;
    const Point<D> step = j.lu().solve(r);
    u -= step;
    if (!u.allFinite() || u.cwiseAbs().maxCoeff() > 10) return std::nullopt;
    if (step.norm() < 1e-13) return u;
  }
  return std::nullopt;
}

/// True when p lies in the element (reference coordinates within [-margin, 1 + margin]).
template <int D>
bool inside_element(const CornerPoints<D>& x, const Point<D>& p, double tol, double margin = 1e-9) {
  const auto u = reference_coordinates<D>(x, p, tol);
  return u && u->minCoeff() >= -margin && u->maxCoeff() <= 1 + margin;
}

}  // namespace pillow
