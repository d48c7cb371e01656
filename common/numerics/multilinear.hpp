#pragma once
/// @file multilinear.hpp
/// The multilinear map of the reference cube [0,1]^N onto 2^N corner points
/// (corner c in the Cube<N> bit order: its weight is prod_d (c_d ? u_d :
/// 1 - u_d)), its tangents, its inverse by Newton's method, and the exact
/// measure of a D-cube element. The one copy of the multilinear basis: the
/// grid's parametric-to-physical map (kernel/structured_grid.hpp), the
/// external checks' point location, smoothing and the claims all use it.

#include <Eigen/Dense>
#include <array>
#include <optional>

#include "corner_jacobian.hpp"
#include "point.hpp"

namespace pillow {

template <int N>
using Reference = Eigen::Matrix<double, N, 1>;

/// Weight of corner c at reference point u: prod_d (c_d ? u_d : 1 - u_d).
template <int N>
double multilinear_weight(int c, const Reference<N>& u) {
  double w = 1;
  for (int d = 0; d < N; ++d) w *= ((c >> d) & 1) ? u[d] : 1 - u[d];
  return w;
}

/// The derivative of corner c's weight along reference axis a.
template <int N>
double multilinear_weight_derivative(int c, int a, const Reference<N>& u) {
  double w = ((c >> a) & 1) ? 1.0 : -1.0;
  for (int d = 0; d < N; ++d)
    if (d != a) w *= ((c >> d) & 1) ? u[d] : 1 - u[d];
  return w;
}

/// The multilinear map of corner points x (N-cube in D-space) at u.
template <int N, int D>
Point<D> multilinear_point(const std::array<Point<D>, (1 << N)>& x, const Reference<N>& u) {
  Point<D> p = Point<D>::Zero();
  for (int c = 0; c < (1 << N); ++c) p += multilinear_weight<N>(c, u) * x[c];
  return p;
}

/// Its tangents at u: column a is the derivative along reference axis a.
template <int N, int D>
Eigen::Matrix<double, D, N> multilinear_tangents(const std::array<Point<D>, (1 << N)>& x, const Reference<N>& u) {
  Eigen::Matrix<double, D, N> j = Eigen::Matrix<double, D, N>::Zero();
  for (int c = 0; c < (1 << N); ++c)
    for (int a = 0; a < N; ++a) j.col(a) += multilinear_weight_derivative<N>(c, a, u) * x[c];
  return j;
}

/// Jacobian of a D-cube element's multilinear map at u.
template <int D>
Eigen::Matrix<double, D, D> multilinear_jacobian(const CornerPoints<D>& x, const Point<D>& u) {
  return multilinear_tangents<D, D>(x, u);
}

/// Exact area (D = 2) or volume (D = 3) of a multilinear element: the
/// integral of det J over the reference cube. det J has degree at most D-1
/// in each reference coordinate, so Gauss–Legendre with two points per axis
/// (exact to degree 3) integrates it exactly. Shared facets of a conformal
/// mesh are the same multilinear patch from both sides, so the measures of
/// a conformal mesh add up to the measure of the domain (claim 6).
/// @param x  the corners; the measure is computed relative to corner 0, so
///           that coordinates far from the origin lose no precision.
template <int D>
double element_measure(const CornerPoints<D>& x);

/// Reference coordinates of p in the element x, when Newton's method finds
/// them (to `tol` in physical distance, or to a step below 1e-13 in
/// reference coordinates); nullopt when it does not converge, e.g. far
/// outside or in an inverted element. Computed relative to corner 0, so that
/// coordinates far from the origin (1e6 and more) lose no precision.
template <int D>
std::optional<Point<D>> reference_coordinates(const CornerPoints<D>& x, const Point<D>& p, double tol);

/// True when p lies in the element (reference coordinates within [-margin, 1 + margin]).
template <int D>
bool inside_element(const CornerPoints<D>& x, const Point<D>& p, double tol, double margin = 1e-9);

extern template double element_measure<2>(const CornerPoints<2>&);
extern template double element_measure<3>(const CornerPoints<3>&);
extern template std::optional<Point<2>> reference_coordinates<2>(const CornerPoints<2>&, const Point<2>&, double);
extern template std::optional<Point<3>> reference_coordinates<3>(const CornerPoints<3>&, const Point<3>&, double);
extern template bool inside_element<2>(const CornerPoints<2>&, const Point<2>&, double, double);
extern template bool inside_element<3>(const CornerPoints<3>&, const Point<3>&, double, double);

}  // namespace pillow
