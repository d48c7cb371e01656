// numerics/corner_jacobian.hpp: the thesis's scaled Jacobian (Fig. 1-1) on
// elements whose value follows by hand.
#include <doctest/doctest.h>

#include <cmath>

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
