#pragma once
/// @file multilinear.inl
/// Bodies of multilinear.hpp's element functions (instantiated for D = 2, 3
/// in numerics2.cpp and numerics3.cpp).

#include <array>
#include <cmath>

#include "bounding_box.hpp"
#include "multilinear.hpp"

namespace pillow {

template <int D>
double element_measure(const CornerPoints<D>& x0) {
  constexpr int n = Cube<D>::corners;
  // w[q][c][a]: the derivative of corner c's weight along axis a at Gauss point q (the 2^D points, weight 1/2^D
  // each), computed once: multilinear_jacobian() at those points, without the weights' products per element.
  static const auto w = [] {
    const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    std::array<std::array<std::array<double, D>, n>, n> t{};
    for (int q = 0; q < n; ++q) {
      Point<D> u;
      for (int d = 0; d < D; ++d) u[d] = g[Cube<D>::coordinate(q, d)];
      for (int c = 0; c < n; ++c)
        for (int a = 0; a < D; ++a) t[q][c][a] = multilinear_weight_derivative<D>(c, a, u);
    }
    return t;
  }();
  CornerPoints<D> x;
  for (int c = 0; c < n; ++c) x[c] = x0[c] - x0[0];
  double v = 0;
  for (int q = 0; q < n; ++q) {
    Eigen::Matrix<double, D, D> j = Eigen::Matrix<double, D, D>::Zero();
    for (int c = 0; c < n; ++c)
      for (int a = 0; a < D; ++a) j.col(a) += w[q][c][a] * x[c];
    v += j.determinant();
  }
  return v / n;
}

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

template <int D>
bool inside_element(const CornerPoints<D>& x, const Point<D>& p, double tol, double margin) {
  // Cheap rejection first. For u in [-margin, 1 + margin]^D the shape functions'
  // negative parts sum to at most s = ((1 + 2 margin)^D - 1) / 2, so x(u) lies in
  // the corners' box grown by s times its extent; p lies within tol of x(u).
  const auto [lo, hi] = bounding_box<D>(x, 0.0);
  double grown = 1;  // (1 + 2 margin)^D, without std::pow (this runs for every candidate of a point location)
  for (int d = 0; d < D; ++d) grown *= 1 + 2 * std::max(margin, 0.0);
  const double s = (grown - 1) / 2 + 1e-12;
  for (int d = 0; d < D; ++d) {
    const double pad = tol + s * (hi[d] - lo[d]);
    if (p[d] < lo[d] - pad || p[d] > hi[d] + pad) return false;  // NaN falls through to Newton, as before
  }
  const auto u = reference_coordinates<D>(x, p, tol);
  return u && u->minCoeff() >= -margin && u->maxCoeff() <= 1 + margin;
}

}  // namespace pillow
