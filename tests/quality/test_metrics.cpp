// Quality metrics (common/quality/metrics.hpp) on hand-made elements whose
// values follow from the definitions by hand: the unit cube, a sheared
// parallelepiped, a twisted hex, an inverted and a degenerate element, and
// the same for quads. Expected values are closed forms, not engine output.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/quality/metrics.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("metrics: the unit cube and square score 1, the Jacobian is the volume") {
  for (double h : {1.0, 0.25, 3.0}) {
    const ElementMetrics m3 = element_metrics<3>(cube<3>(h));
    CHECK(m3.scaled_jacobian == doctest::Approx(1));
    CHECK(m3.verdict_scaled_jacobian == doctest::Approx(1));
    CHECK(m3.shape == doctest::Approx(1));
    CHECK(m3.condition == doctest::Approx(1));
    CHECK(m3.jacobian == doctest::Approx(h * h * h));
    const ElementMetrics m2 = element_metrics<2>(cube<2>(h));
    CHECK(m2.scaled_jacobian == doctest::Approx(1));
    CHECK(m2.shape == doctest::Approx(1));
    CHECK(m2.condition == doctest::Approx(1));
    CHECK(m2.jacobian == doctest::Approx(h * h));
  }
}

TEST_CASE("metrics: a sheared parallelepiped (top face moved by s along x)") {
  for (double s : {0.3, 1.0, 2.5}) {
    CornerPoints<3> x = cube<3>();
    for (int c = 4; c < 8; ++c) x[c][0] += s;
    // Every corner's Jacobian is [[1,0,s],[0,1,0],[0,0,1]] up to column signs:
    // det 1, column lengths 1, 1, sqrt(1+s^2); |A|_F^2 = 3+s^2 = |A^-1|_F^2.
    const ElementMetrics m = element_metrics<3>(x);
    CHECK(m.scaled_jacobian == doctest::Approx(1 / std::sqrt(1 + s * s)));
    CHECK(m.verdict_scaled_jacobian == doctest::Approx(1 / std::sqrt(1 + s * s)));
    CHECK(m.jacobian == doctest::Approx(1));
    CHECK(m.shape == doctest::Approx(3 / (3 + s * s)));
    CHECK(m.condition == doctest::Approx((3 + s * s) / 3));
    // The quad version: a parallelogram.
    CornerPoints<2> q = cube<2>();
    q[2][0] += s;
    q[3][0] += s;
    const ElementMetrics m2 = element_metrics<2>(q);
    CHECK(m2.scaled_jacobian == doctest::Approx(1 / std::sqrt(1 + s * s)));
    CHECK(m2.shape == doctest::Approx(2 / (2 + s * s)));
    CHECK(m2.condition == doctest::Approx((2 + s * s) / 2));
  }
}

TEST_CASE("metrics: a hex twisted by theta about its vertical axis") {
  for (double theta : {0.3, 0.9, M_PI / 2}) {
    CornerPoints<3> x = cube<3>();
    const double c = std::cos(theta), s = std::sin(theta);
    for (int k = 4; k < 8; ++k) {
      const double u = x[k][0] - 0.5, v = x[k][1] - 0.5;
      x[k][0] = 0.5 + c * u - s * v;
      x[k][1] = 0.5 + s * u + c * v;
    }
    // Corner 0's vertical edge runs to the rotated (0,0,1): (dx, dy, 1) with
    // (dx, dy) = R(theta)(-1/2,-1/2) + (1/2,1/2); its other edges stay unit
    // and orthogonal, and every corner is congruent to it.
    const double dx = 0.5 - 0.5 * c + 0.5 * s, dy = 0.5 - 0.5 * s - 0.5 * c;
    CHECK(element_metrics<3>(x).scaled_jacobian == doctest::Approx(1 / std::sqrt(1 + dx * dx + dy * dy)));
    // The centre's axes are the mean edges: ((1+c)/2, s/2, 0), (-s/2, (1+c)/2, 0),
    // (0, 0, 1): det (1+c)/2, below every corner's det 1; scaled it is 1.
    CHECK(element_metrics<3>(x).jacobian == doctest::Approx((1 + c) / 2));
    CHECK(scaled_determinant<3>(centre_jacobian<3>(x)) == doctest::Approx(1));
  }
}

TEST_CASE("metrics: inverted elements score below 0, the condition number is infinite") {
  CornerPoints<3> x = cube<3>();
  for (auto& p : x) p[0] = -p[0];  // mirror: every corner det -1
  const ElementMetrics m = element_metrics<3>(x);
  CHECK(m.scaled_jacobian == doctest::Approx(-1));
  CHECK(m.verdict_scaled_jacobian == doctest::Approx(-1));
  CHECK(m.jacobian == doctest::Approx(-1));
  CHECK(m.shape == 0);
  CHECK(m.condition == std::numeric_limits<double>::infinity());
  // One corner pushed through the opposite face: that corner inverted only.
  CornerPoints<3> y = cube<3>();
  y[0] = Point<3>(0.2, 0.2, 1.5);
  CHECK(element_metrics<3>(y).scaled_jacobian < 0);
  // A clockwise quad: signed, unlike Verdict's quad scaled Jacobian (SPEC §3).
  CornerPoints<2> q = cube<2>();
  std::swap(q[1], q[2]);
  CHECK(element_metrics<2>(q).scaled_jacobian == doctest::Approx(-1));
}

TEST_CASE("metrics: a degenerate edge gives 0, never a number out of range") {
  CornerPoints<3> x = cube<3>();
  x[1] = x[0];  // the edge 0-1 has zero length
  const ElementMetrics m = element_metrics<3>(x);
  CHECK(m.scaled_jacobian == 0);
  CHECK(m.shape == 0);
  CHECK(m.condition == std::numeric_limits<double>::infinity());
  CHECK_FALSE(std::isnan(m.verdict_scaled_jacobian));
  CornerPoints<2> q = cube<2>();
  q[3] = q[2];
  CHECK(element_metrics<2>(q).scaled_jacobian == 0);
}
