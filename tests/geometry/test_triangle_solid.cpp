// geometry/triangle_solid.hpp: closest points, solid angles, a closed cube's inside and distance.
#include <doctest/doctest.h>

#include "common/geometry/triangle_solid.hpp"

using namespace pillow;
using Eigen::Vector3d;

namespace triangle_solid_test {

/// The unit cube [0,1]^3 as 12 outward triangles.
io::TriangleSurface unit_cube() {
  io::TriangleSurface s;
  for (int c = 0; c < 8; ++c) s.points.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  auto quad = [&](int a, int b, int c, int d) {
    s.triangles.push_back({a, b, c});
    s.triangles.push_back({a, c, d});
  };
  quad(0, 2, 3, 1);  // z = 0, normal -z
  quad(4, 5, 7, 6);  // z = 1
  quad(0, 1, 5, 4);  // y = 0
  quad(2, 6, 7, 3);  // y = 1
  quad(0, 4, 6, 2);  // x = 0
  quad(1, 3, 7, 5);  // x = 1
  return s;
}

}  // namespace triangle_solid_test

TEST_CASE("closest point on a triangle: each Voronoi region") {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK((geometry::closest_point_on_triangle({-1, -1, 3}, a, b, c) - a).norm() == 0);
  CHECK((geometry::closest_point_on_triangle({2, -1, 0}, a, b, c) - b).norm() == 0);
  CHECK((geometry::closest_point_on_triangle({0.5, -2, 1}, a, b, c) - Vector3d(0.5, 0, 0)).norm() < 1e-15);
  CHECK((geometry::closest_point_on_triangle({1, 1, 0}, a, b, c) - Vector3d(0.5, 0.5, 0)).norm() < 1e-15);
  CHECK((geometry::closest_point_on_triangle({0.2, 0.3, -4}, a, b, c) - Vector3d(0.2, 0.3, 0)).norm() < 1e-15);
}

TEST_CASE("solid angle: an octant's triangle subtends 4π/8 at the origin") {
  const double w = geometry::solid_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  CHECK(w == doctest::Approx(4 * 3.14159265358979323846 / 8));
  CHECK(geometry::solid_angle({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}) == doctest::Approx(-w));
}

TEST_CASE("a closed cube: winding number 1 inside, 0 outside, signed distances") {
  const geometry::TriangleSolid cube(triangle_solid_test::unit_cube());
  CHECK(cube.winding_number({0.5, 0.5, 0.5}) == doctest::Approx(1));
  CHECK(cube.winding_number({0.1, 0.9, 0.3}) == doctest::Approx(1));
  CHECK(cube.winding_number({1.5, 0.5, 0.5}) == doctest::Approx(0).epsilon(1e-12));
  CHECK(cube.signed_distance({0.5, 0.5, 0.75}) == doctest::Approx(-0.25));
  CHECK(cube.signed_distance({2, 0.5, 0.5}) == doctest::Approx(1));
  CHECK(cube.signed_distance({2, 2, 0.5}) == doctest::Approx(std::sqrt(2.0)));
}
