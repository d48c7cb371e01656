// numerics/multilinear.hpp: the multilinear map, its tangents, its inverse
// (a round trip through random points of warped elements), and the exact
// measure of elements whose volume is known in closed form.
#include <doctest/doctest.h>

#include <random>

#include "common/numerics/multilinear.hpp"

using namespace pillow;

namespace {
template <int D>
CornerPoints<D> warped(std::mt19937& rng, double amount) {
  std::uniform_real_distribution<double> jitter(-amount, amount);
  CornerPoints<D> x;
  for (int c = 0; c < Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d) x[c][d] = Cube<D>::coordinate(c, d) * (1.0 + 0.3 * d) + jitter(rng);
  return x;
}
}  // namespace

TEST_CASE("multilinear map: weights sum to one, corners map to corners") {
  std::mt19937 rng(7);
  const CornerPoints<3> x = warped<3>(rng, 0.2);
  for (int c = 0; c < 8; ++c) {
    Point<3> u;
    for (int d = 0; d < 3; ++d) u[d] = Cube<3>::coordinate(c, d);
    CHECK((multilinear_point<3, 3>(x, u) - x[c]).norm() < 1e-15);
  }
  const Point<3> u(0.3, 0.6, 0.2);
  double sum = 0;
  for (int c = 0; c < 8; ++c) sum += multilinear_weight<3>(c, u);
  CHECK(sum == doctest::Approx(1.0));
  // Tangents by central differences.
  const auto t = multilinear_tangents<3, 3>(x, u);
  for (int a = 0; a < 3; ++a) {
    Point<3> up = u, down = u;
    up[a] += 1e-6;
    down[a] -= 1e-6;
    CHECK(((multilinear_point<3, 3>(x, up) - multilinear_point<3, 3>(x, down)) / 2e-6 - t.col(a)).norm() < 1e-8);
  }
}

TEST_CASE("multilinear inverse: reference_coordinates round-trips random points of warped elements") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const CornerPoints<3> x = warped<3>(rng, 0.15);
    const Point<3> u(unit(rng), unit(rng), unit(rng));
    const auto back = reference_coordinates<3>(x, multilinear_point<3, 3>(x, u), 1e-13);
    REQUIRE(back.has_value());
    CHECK((*back - u).norm() < 1e-9);
    CHECK(inside_element<3>(x, multilinear_point<3, 3>(x, u), 1e-13));
  }
  const CornerPoints<2> q = warped<2>(rng, 0.1);
  CHECK_FALSE(inside_element<2>(q, Point<2>(5, 5), 1e-13));  // far outside
}

TEST_CASE("inside_element: its box rejection keeps every point within the reference margin") {
  // The margin is in reference coordinates; a corner of [-m, 1 + m]^D of a
  // warped element can lie outside the corners' box, and must still count.
  std::mt19937 rng(12);
  const double m = 1e-3;
  for (int trial = 0; trial < 200; ++trial) {
    const CornerPoints<3> x = warped<3>(rng, 0.15);
    for (int c = 0; c < 8; ++c) {
      Point<3> inside, outside;
      for (int d = 0; d < 3; ++d) {
        const bool hi = (c >> d) & 1;
        inside[d] = hi ? 1 + 0.9 * m : -0.9 * m;
        outside[d] = hi ? 1 + 1.5 * m : -1.5 * m;
      }
      CHECK(inside_element<3>(x, multilinear_point<3, 3>(x, inside), 1e-13, m));
      CHECK_FALSE(inside_element<3>(x, multilinear_point<3, 3>(x, outside), 1e-13, m));
    }
  }
}

TEST_CASE("element measure: exact for boxes, parallelepipeds and a bilinear quad") {
  CornerPoints<3> box;
  for (int c = 0; c < 8; ++c) box[c] = Point<3>(2.0 * (c & 1), 3.0 * (c >> 1 & 1), 0.5 * (c >> 2 & 1));
  CHECK(element_measure<3>(box) == doctest::Approx(3.0));
  CornerPoints<3> sheared = box;
  for (int c = 4; c < 8; ++c) sheared[c][0] += 1.7;  // top face moved: volume unchanged
  CHECK(element_measure<3>(sheared) == doctest::Approx(3.0));
  // A trapezoid: parallel sides 1 and 3 at distance 2 -> area 4.
  const CornerPoints<2> trapezoid{Point<2>(0, 0), Point<2>(3, 0), Point<2>(1, 2), Point<2>(2, 2)};
  CHECK(element_measure<2>(trapezoid) == doctest::Approx(4.0));
  // Far from the origin the measure keeps its precision.
  CornerPoints<3> far = box;
  for (auto& p : far) p += Point<3>::Constant(1e7);
  CHECK(element_measure<3>(far) == doctest::Approx(3.0).epsilon(1e-12));
}
