#pragma once
/// @file metrics.hpp
/// Element quality metrics of quads and hexes, each from the Jacobian matrix
/// A_c at corner c (corner_jacobian.hpp: column d is the edge from c toward
/// c ^ (1 << d), oriented along +axis d). One generic loop over the 2^D
/// corners of Cube<D>; no corner is written out.
///
/// Definitions (cited, not copied):
///  - thesis scaled Jacobian (Malone, Fig. 1-1): min over corners of
///    det(A_c) / prod_d |A_c e_d|; unit cube = 1, inverted corner < 0.
///  - Verdict scaled Jacobian (Stimpson, Ernst, Knupp, Pébay, Thompson,
///    "The Verdict Geometric Quality Library", SAND2007-1751, hex and quad
///    "Scaled Jacobian"): for hexes the minimum also runs over the centre
///    point, whose Jacobian has the principal axes as columns (the mean of
///    the four edges along each axis); for quads it is the corners only.
///    Verdict's quad version takes its sign from the quad's own normal and so
///    is unsigned for a clockwise planar quad; ours is signed (SPEC §3).
///  - Jacobian (Verdict "Jacobian"): min of det(A) over the corners and, for
///    hexes, the centre (Verdict's principal axes, sums of four edges, over 4
///    each: the mean edges, so a cube of side h gives h^3).
///  - shape / mean ratio at the corners (Verdict "Shape"; Knupp, "Achieving
///    finite element mesh quality via optimization of the Jacobian matrix
///    norm and associated quantities", IJNME 48 (2000)): min over corners of
///    D det(A)^(2/D) / |A|_F^2; 1 for a cube, 0 when a corner is not positive.
///  - condition number (Verdict "Condition"; Knupp 2000): max over corners
///    of |A|_F |A^-1|_F / D; 1 for a cube, +inf when a corner is not positive.

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "../numerics/corner_jacobian.hpp"

namespace pillow {

/// Mean ratio (Knupp 2000) of one corner's Jacobian: D det^(2/D) / |A|_F^2,
/// 0 when det <= 0.
template <int D>
double corner_mean_ratio(const Eigen::Matrix<double, D, D>& a) {
  const double det = a.determinant();
  const double frob2 = a.squaredNorm();
  if (!(det > 0) || !(frob2 > 0)) return 0;
  return D * std::pow(det, 2.0 / D) / frob2;
}

/// Condition number |A|_F |A^-1|_F / D of one corner's Jacobian; +inf when
/// det <= 0.
template <int D>
double corner_condition(const Eigen::Matrix<double, D, D>& a) {
  const double det = a.determinant();
  if (!(det > 0)) return std::numeric_limits<double>::infinity();
  return a.norm() * a.inverse().norm() / D;
}

/// Every metric of one element.
struct ElementMetrics {
  double scaled_jacobian = 0;          ///< thesis Fig. 1-1, corners only
  double verdict_scaled_jacobian = 0;  ///< hexes: corners and centre; quads: corners
  double jacobian = 0;                 ///< min det(A): corners (and hex centre)
  double shape = 0;                    ///< min corner mean ratio
  double condition = 0;                ///< max corner condition number
};

/// All metrics of the element with corners x (Cube<D> order).
template <int D>
ElementMetrics element_metrics(const CornerPoints<D>& x);

/// The metrics by name, for reports and cell data.
enum class Metric { ScaledJacobian, VerdictScaledJacobian, Jacobian, Shape, Condition };
inline constexpr std::array<Metric, 5> all_metrics = {Metric::ScaledJacobian, Metric::VerdictScaledJacobian,
                                                      Metric::Jacobian, Metric::Shape, Metric::Condition};

std::string_view metric_name(Metric m);

double metric_value(const ElementMetrics& e, Metric m);

extern template ElementMetrics element_metrics<2>(const CornerPoints<2>& x);
extern template ElementMetrics element_metrics<3>(const CornerPoints<3>& x);

}  // namespace pillow
