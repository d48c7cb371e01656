#pragma once
/// @file corner_jacobian.hpp
/// Corner Jacobians of a D-cube element and the thesis's scaled Jacobian
/// (thesis Fig. 1-1; SPEC §3 "Scaled Jacobian"): at each corner the
/// determinant of the D unit edge vectors toward its neighbours, the minimum
/// over the 2^D corners. A unit cube gives +1, an inverted corner a negative
/// value. One generic loop over Cube<D> corners; no corner is unrolled.

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cube.hpp"
#include "point.hpp"

namespace pillow {

template <int D>
using CornerPoints = std::array<Point<D>, Cube<D>::corners>;

/// Jacobian matrix at corner c: column d is the edge from c toward
/// c ^ (1 << d), oriented along +axis d of the reference cube.
template <int D>
Eigen::Matrix<double, D, D> corner_jacobian(const CornerPoints<D>& x, int c) {
  Eigen::Matrix<double, D, D> j;
  for (int d = 0; d < D; ++d) {
    const double sign = Cube<D>::coordinate(c, d) ? -1.0 : 1.0;
    j.col(d) = sign * (x[Cube<D>::neighbour(c, d)] - x[c]);
  }
  return j;
}

/// Determinant of the corner Jacobian at c.
template <int D>
double corner_determinant(const CornerPoints<D>& x, int c) {
  return corner_jacobian<D>(x, c).determinant();
}

/// scaled_determinant below with A's column lengths given, e.g. where corners
/// share an edge and one square root serves both.
/// @param lengths  lengths[d] = a.col(d).norm() (of -a.col(d) is the same); with these, the result is
///                 scaled_determinant(a), bit for bit.
template <int D>
double scaled_determinant(const Eigen::Matrix<double, D, D>& a, const Eigen::Matrix<double, D, 1>& lengths) {
  double product = 1;  // product of the edge lengths
  for (int d = 0; d < D; ++d) product *= lengths[d];
  if (product == 0) return 0;
  return a.determinant() / product;
}

/// det(A) divided by the product of A's column lengths: the determinant of
/// the unit edge vectors; 0 when a column has zero length.
template <int D>
double scaled_determinant(const Eigen::Matrix<double, D, D>& a) {
  Eigen::Matrix<double, D, 1> lengths;
  for (int d = 0; d < D; ++d) lengths[d] = a.col(d).norm();
  return scaled_determinant<D>(a, lengths);
}

/// Scaled corner Jacobian at corner c (thesis Fig. 1-1).
template <int D>
double scaled_corner_jacobian(const CornerPoints<D>& x, int c) {
  return scaled_determinant<D>(corner_jacobian<D>(x, c));
}

template <int D>
using EdgeLengths = std::array<double, Cube<D>::edges>;

/// The lengths of an element's edges, in Cube<D>::for_each_edge's order: each edge's square root once, where the
/// corners' scaled Jacobians take it at both its ends.
template <int D>
EdgeLengths<D> edge_lengths(const CornerPoints<D>& x) {
  EdgeLengths<D> out{};
  Cube<D>::for_each_edge([&](int i, int c, int k) { out[static_cast<std::size_t>(i)] = (x[k] - x[c]).norm(); });
  return out;
}

/// The column lengths of corner c's Jacobian (corner_jacobian), from the element's edge_lengths.
template <int D>
Eigen::Matrix<double, D, 1> corner_column_lengths(const EdgeLengths<D>& edges, int c) {
  Eigen::Matrix<double, D, 1> out;
  for (int d = 0; d < D; ++d) out[d] = edges[static_cast<std::size_t>(Cube<D>::edge(c, d))];
  return out;
}

/// scaled_corner_jacobian(x, c) with the element's edge_lengths(x) given: the same value, bit for bit (a column
/// and the edge it reverses have the same length).
template <int D>
double scaled_corner_jacobian(const CornerPoints<D>& x, int c, const EdgeLengths<D>& edges) {
  return scaled_determinant<D>(corner_jacobian<D>(x, c), corner_column_lengths<D>(edges, c));
}

/// The column lengths of the Jacobians of the corners that move with corner k of an element (k itself and its D
/// edge neighbours: no other corner's edges end at k) while k moves: the edges away from k are measured once
/// (start), and each of the D edges at k once per position (move), shared by corner k and the neighbour at its
/// other end. scaled_determinant(corner_jacobian(x, c), of(d)) is scaled_corner_jacobian(x, c), bit for bit.
template <int D>
struct MovingCornerLengths {
  using Lengths = Eigen::Matrix<double, D, 1>;
  /// Entry 0: corner k's column lengths; entry 1 + a: corner neighbour(k, a)'s.
  std::array<Lengths, D + 1> columns;

  /// Every length, from the corners x.
  void start(const CornerPoints<D>& x, int k) {
    for (int a = 0; a < D; ++a) {
      const int c = Cube<D>::neighbour(k, a);
      for (int d = 0; d < D; ++d)
        if (d != a) columns[1 + a][d] = (x[Cube<D>::neighbour(c, d)] - x[c]).norm();
    }
    move(x, k);
  }
  /// The lengths of the edges at k, with k at x[k] (the other corners where start() saw them).
  void move(const CornerPoints<D>& x, int k) {
    for (int a = 0; a < D; ++a) columns[0][a] = columns[1 + a][a] = (x[Cube<D>::neighbour(k, a)] - x[k]).norm();
  }
  /// The column lengths of corner k's Jacobian (d < 0) or of corner neighbour(k, d)'s.
  const Lengths& of(int d) const { return columns[static_cast<std::size_t>(d + 1)]; }
  /// The shortest edge at corner k.
  double shortest_at_k() const {
    double m = std::numeric_limits<double>::infinity();
    for (int a = 0; a < D; ++a) m = std::min(m, columns[0][a]);
    return m;
  }
};

/// Jacobian matrix at the element centre: column d is the mean of the
/// 2^(D-1) edges along axis d (Verdict's principal axes divided by 2^(D-1)).
/// For a quad its determinant is the mean of the corner determinants (the
/// bilinear map's is affine), so only a hex's centre adds a condition.
template <int D>
Eigen::Matrix<double, D, D> centre_jacobian(const CornerPoints<D>& x) {
  Eigen::Matrix<double, D, D> j = Eigen::Matrix<double, D, D>::Zero();
  for (int c = 0; c < Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d)
      if (!Cube<D>::coordinate(c, d)) j.col(d) += x[Cube<D>::neighbour(c, d)] - x[c];
  return j / static_cast<double>(Cube<D>::corners_per_facet);
}

/// The thesis's scaled Jacobian of an element (Fig. 1-1): minimum over corners.
template <int D>
double scaled_jacobian(const CornerPoints<D>& x) {
  double m = std::numeric_limits<double>::infinity();
  for (int c = 0; c < Cube<D>::corners; ++c) m = std::min(m, scaled_corner_jacobian<D>(x, c));
  return m;
}

/// The gradient of det(A) with respect to A's entries: column d is d det / d a_d (the cofactors of column d; for
/// D = 3, a_{d+1} x a_{d+2}).
template <int D>
Eigen::Matrix<double, D, D> determinant_gradient(const Eigen::Matrix<double, D, D>& a) {
  static_assert(D == 2 || D == 3, "quads and hexes");
  Eigen::Matrix<double, D, D> g;
  if constexpr (D == 2) {
    g.col(0) << a(1, 1), -a(0, 1);
    g.col(1) << -a(1, 0), a(0, 0);
  } else {
    for (int d = 0; d < 3; ++d) g.col(d) = a.col((d + 1) % 3).cross(a.col((d + 2) % 3));
  }
  return g;
}

/// The gradient of scaled_determinant(A) = det(A) / prod |a_d| with respect to A's entries: column d is
/// cof_d / prod |a| - q a_d / |a_d|^2 (cof = determinant_gradient). Zero when a column has zero length (where
/// scaled_determinant is 0 by definition).
/// @param q  scaled_determinant(a), computed by the caller.
/// @param column_lengths  A's column lengths (as scaled_determinant's overload takes them): the same gradient, bit
///                        for bit.
template <int D>
Eigen::Matrix<double, D, D> scaled_determinant_gradient(const Eigen::Matrix<double, D, D>& a, double q,
                                                        const Eigen::Matrix<double, D, 1>& column_lengths) {
  double lengths = 1;
  for (int d = 0; d < D; ++d) lengths *= column_lengths[d];
  if (lengths == 0) return Eigen::Matrix<double, D, D>::Zero();
  Eigen::Matrix<double, D, D> g = determinant_gradient<D>(a) / lengths;
  for (int d = 0; d < D; ++d) g.col(d) -= q * a.col(d) / a.col(d).squaredNorm();
  return g;
}

/// scaled_determinant_gradient with A's column lengths computed here.
template <int D>
Eigen::Matrix<double, D, D> scaled_determinant_gradient(const Eigen::Matrix<double, D, D>& a, double q) {
  Eigen::Matrix<double, D, 1> lengths;
  for (int d = 0; d < D; ++d) lengths[d] = a.col(d).norm();
  return scaled_determinant_gradient<D>(a, q, lengths);
}

/// scaled_determinant(A) and its gradient (scaled_determinant_gradient) in one pass: the column lengths once, and
/// the determinant from the cofactors (a_0 . cof_0), so within rounding of scaled_determinant, not bit for bit.
/// @param g  set to the gradient (0 where a column has zero length).
/// @return q, 0 where a column has zero length.
template <int D>
double scaled_determinant_and_gradient(const Eigen::Matrix<double, D, D>& a, Eigen::Matrix<double, D, D>& g) {
  Eigen::Matrix<double, D, 1> length2;
  double lengths = 1;
  for (int d = 0; d < D; ++d) {
    length2[d] = a.col(d).squaredNorm();
    lengths *= std::sqrt(length2[d]);
  }
  if (lengths == 0) {
    g.setZero();
    return 0;
  }
  const Eigen::Matrix<double, D, D> cofactors = determinant_gradient<D>(a);
  const double q = a.col(0).dot(cofactors.col(0)) / lengths;
  g = cofactors / lengths;
  for (int d = 0; d < D; ++d) g.col(d) -= (q / length2[d]) * a.col(d);
  return q;
}

/// Adds weight times the gradient of a function of corner c's Jacobian (dA: its gradient with respect to the
/// Jacobian's entries) to the gradient with respect to the corner points, `out` (corner_jacobian's columns
/// are the signed edges from c toward its neighbours).
template <int D>
void add_corner_jacobian_gradient(int c, const Eigen::Matrix<double, D, D>& da, double weight, CornerPoints<D>& out) {
  for (int d = 0; d < D; ++d) {
    const double sign = Cube<D>::coordinate(c, d) ? -weight : weight;
    out[Cube<D>::neighbour(c, d)] += sign * da.col(d);
    out[c] -= sign * da.col(d);
  }
}

/// The same for the centre Jacobian (centre_jacobian: column d is the mean of the edges along axis d).
template <int D>
void add_centre_jacobian_gradient(const Eigen::Matrix<double, D, D>& da, double weight, CornerPoints<D>& out) {
  const double w = weight / static_cast<double>(Cube<D>::corners_per_facet);
  for (int c = 0; c < Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d)
      if (!Cube<D>::coordinate(c, d)) {
        out[Cube<D>::neighbour(c, d)] += w * da.col(d);
        out[c] -= w * da.col(d);
      }
}

/// The gradient with respect to corner point k alone of a function of corner c's Jacobian (dA: its gradient
/// with respect to the Jacobian's entries): add_corner_jacobian_gradient's out[k], without the other corners'.
template <int D>
Point<D> corner_jacobian_gradient_at(int c, int k, const Eigen::Matrix<double, D, D>& da) {
  Point<D> g = Point<D>::Zero();
  for (int d = 0; d < D; ++d) {
    const double sign = Cube<D>::coordinate(c, d) ? -1.0 : 1.0;
    if (Cube<D>::neighbour(c, d) == k) g += sign * da.col(d);
    if (c == k) g -= sign * da.col(d);
  }
  return g;
}

/// The same for the centre Jacobian: add_centre_jacobian_gradient's out[k] (corner k ends one edge along each
/// axis d, at its far end where x_d = 1).
template <int D>
Point<D> centre_jacobian_gradient_at(int k, const Eigen::Matrix<double, D, D>& da) {
  Point<D> g = Point<D>::Zero();
  for (int d = 0; d < D; ++d) g += (Cube<D>::coordinate(k, d) ? 1.0 : -1.0) * da.col(d);
  return g / static_cast<double>(Cube<D>::corners_per_facet);
}

/// Number of corners with a non-positive determinant.
template <int D>
int nonpositive_corners(const CornerPoints<D>& x) {
  int n = 0;
  for (int c = 0; c < Cube<D>::corners; ++c) n += corner_determinant<D>(x, c) <= 0;
  return n;
}

}  // namespace pillow
