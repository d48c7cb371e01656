// numerics/corner_jacobian.hpp: the thesis's scaled Jacobian (Fig. 1-1) on
// elements whose value follows by hand, and its gradient with respect to the
// corner points against central differences.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "common/numerics/corner_jacobian.hpp"

using namespace pillow;


TEST_CASE("scaled Jacobian: unit cube is 1, a mirrored cube is -1, a shear gives its sine") {
  CornerPoints<3> x;
  for (int c = 0; c < 8; ++c)
    x[c] = Eigen::Vector3d(Cube<3>::coordinate(c, 0), Cube<3>::coordinate(c, 1), Cube<3>::coordinate(c, 2));
  CHECK(scaled_jacobian<3>(x) == doctest::Approx(1.0));
  CHECK(nonpositive_corners<3>(x) == 0);
  CornerPoints<3> m = x;
  for (auto& p : m) p[0] = -p[0];
  CHECK(scaled_jacobian<3>(m) == doctest::Approx(-1.0));
  CHECK(nonpositive_corners<3>(m) == 8);
  CornerPoints<2> s;
  for (int c = 0; c < 4; ++c)
    s[c] = Eigen::Vector2d(Cube<2>::coordinate(c, 0) + 1.0 * Cube<2>::coordinate(c, 1), Cube<2>::coordinate(c, 1));
  CHECK(scaled_jacobian<2>(s) == doctest::Approx(std::sqrt(0.5)));  // 45 degree shear: sin 45
}

namespace {

/// A D-cube with every corner moved by up to a quarter of its edge (valid, and far from every kink).
template <int D>
CornerPoints<D> jiggled_cube(std::mt19937& rng) {
  std::uniform_real_distribution<double> jiggle(-0.25, 0.25);
  CornerPoints<D> x;
  for (int c = 0; c < Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d) x[c][d] = Cube<D>::coordinate(c, d) + jiggle(rng);
  return x;
}

/// The gradient of f (corner points -> double) with respect to corner k, coordinate d, by central differences.
template <int D, class F>
double central_difference(CornerPoints<D> x, int k, int d, F&& f) {
  constexpr double h = 1e-6;
  x[k][d] += h;
  const double plus = f(x);
  x[k][d] -= 2 * h;
  return (plus - f(x)) / (2 * h);
}

template <int D>
void check_gradients(std::mt19937& rng) {
  for (int trial = 0; trial < 20; ++trial) {
    const CornerPoints<D> x = jiggled_cube<D>(rng);
    // Corner c's scaled Jacobian and, in 3D, the centre's, each as a function of all the corner points.
    for (int c = -1; c < Cube<D>::corners; ++c) {
      if (c < 0 && D == 2) continue;
      auto q = [c](const CornerPoints<D>& at) {
        return scaled_determinant<D>(c < 0 ? centre_jacobian<D>(at) : corner_jacobian<D>(at, c));
      };
      const Eigen::Matrix<double, D, D> a = c < 0 ? centre_jacobian<D>(x) : corner_jacobian<D>(x, c);
      CornerPoints<D> g;
      g.fill(Point<D>::Zero());
      if (c < 0)
        add_centre_jacobian_gradient<D>(scaled_determinant_gradient<D>(a, q(x)), 1.0, g);
      else
        add_corner_jacobian_gradient<D>(c, scaled_determinant_gradient<D>(a, q(x)), 1.0, g);
      // The one-pass form gives the same value and gradient, within rounding.
      Eigen::Matrix<double, D, D> fused;
      CHECK(scaled_determinant_and_gradient<D>(a, fused) == doctest::Approx(q(x)).epsilon(1e-14));
      CHECK((fused - scaled_determinant_gradient<D>(a, q(x))).norm() <= 1e-13);
      for (int k = 0; k < Cube<D>::corners; ++k) {
        // One corner point's share alone is the whole gradient's at that point.
        const Point<D> at =
            c < 0 ? centre_jacobian_gradient_at<D>(k, fused) : corner_jacobian_gradient_at<D>(c, k, fused);
        for (int d = 0; d < D; ++d) {
          CAPTURE(D);
          CAPTURE(c);
          CAPTURE(k);
          CAPTURE(d);
          CHECK(g[k][d] == doctest::Approx(central_difference<D>(x, k, d, q)).epsilon(1e-6).scale(1));
          CHECK(at[d] == doctest::Approx(g[k][d]).epsilon(1e-12).scale(1));
        }
      }
    }
  }
}

}  // namespace

// (No ';' in a test's name: ctest's discovery would split it in two.)
TEST_CASE(
    "scaled Jacobian's gradient: corners and centre against central differences, 2D and 3D, with the one-pass form "
    "and one corner point's share") {
  std::mt19937 rng(20261222);
  check_gradients<2>(rng);
  check_gradients<3>(rng);
  // A zero-length column: the scaled determinant is 0 by definition, and so is its gradient.
  CHECK(scaled_determinant_gradient<2>(Eigen::Matrix2d::Zero(), 0.0).isZero());
  Eigen::Matrix2d g = Eigen::Matrix2d::Ones();
  CHECK(scaled_determinant_and_gradient<2>(Eigen::Matrix2d::Zero(), g) == 0.0);
  CHECK(g.isZero());
}

namespace {
/// On random elements (unit cubes or squares with every corner moved by up to 0.6, many of them folded), the
/// scaled corner Jacobians and their gradients from edge_lengths equal those from scratch, bit for bit; returns
/// how many differ.
template <int D>
int shared_length_differences(int draws) {
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6);
  int differ = 0;
  for (int i = 0; i < draws; ++i) {
    CornerPoints<D> x;
    for (int c = 0; c < Cube<D>::corners; ++c)
      for (int d = 0; d < D; ++d) x[c][d] = Cube<D>::coordinate(c, d) + jitter(random);
    const EdgeLengths<D> edges = edge_lengths<D>(x);
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(x, c);
      const double q = scaled_corner_jacobian<D>(x, c);
      differ += !(scaled_corner_jacobian<D>(x, c, edges) == q);
      const Eigen::Matrix<double, D, 1> columns = corner_column_lengths<D>(edges, c);
      differ += !(scaled_determinant<D>(a, columns) == q);
      differ += !(scaled_determinant_gradient<D>(a, q, columns) == scaled_determinant_gradient<D>(a, q));
    }
  }
  return differ;
}
}  // namespace

TEST_CASE("corner Jacobian: each edge's length once, shared by its two corners, gives the same values bit for bit") {
  CHECK(shared_length_differences<2>(500) == 0);
  CHECK(shared_length_differences<3>(500) == 0);
}
