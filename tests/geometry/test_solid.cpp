// geometry/solid.hpp: exact signed distances of the implicit parts, unions, parsing, the cut test.
#include <doctest/doctest.h>

#include "common/geometry/solid.hpp"

using namespace pillow;
using Eigen::Vector3d;

TEST_CASE("signed distances: sphere, torus, box, and their union") {
  const geometry::Part sphere = geometry::Sphere{{0, 0, 0}, 2};
  CHECK(geometry::signed_distance(sphere, {3, 0, 0}) == doctest::Approx(1));
  CHECK(geometry::signed_distance(sphere, {0, 0, 0}) == doctest::Approx(-2));
  const geometry::Part torus = geometry::Torus{{0, 0, 0}, 3, 1};
  CHECK(geometry::signed_distance(torus, {3, 0, 0}) == doctest::Approx(-1));
  CHECK(geometry::signed_distance(torus, {0, 0, 0}) == doctest::Approx(2));
  CHECK(geometry::signed_distance(torus, {0, 3, 2}) == doctest::Approx(1));
  const geometry::Part box = geometry::Box{{0, 0, 0}, {2, 4, 6}};
  CHECK(geometry::signed_distance(box, {1, 1, 1}) == doctest::Approx(-1));
  CHECK(geometry::signed_distance(box, {3, 5, 3}) == doctest::Approx(std::sqrt(2.0)));
  CHECK(geometry::signed_distance(box, {1, 2, 7}) == doctest::Approx(1));
  geometry::Solid u;
  u.add(sphere);
  u.add(geometry::Sphere{{10, 0, 0}, 1});
  CHECK(u.signed_distance({7, 0, 0}) == doctest::Approx(2));
  CHECK(u.inside({10.5, 0, 0}));
  CHECK_FALSE(u.inside({5, 0, 0}));
}

TEST_CASE("--geometry parsing: kinds per dimension and one-line errors") {
  CHECK(std::holds_alternative<geometry::Sphere>(geometry::parse_part("sphere:8,8,8,5", 3)));
  CHECK(std::holds_alternative<geometry::Torus>(geometry::parse_part("torus:8,8,8,5,2", 3)));
  CHECK(std::holds_alternative<geometry::Sphere>(geometry::parse_part("circle:1,2,3", 2)));
  CHECK(std::holds_alternative<geometry::Box>(geometry::parse_part("box:0,1,0,2", 2)));
  // A 2D box's distance is the 2D one, however deep inside (it once stopped at the z extent, 1).
  CHECK(geometry::signed_distance(geometry::parse_part("box:0,100,0,100", 2), {50, 40, 0}) == doctest::Approx(-40));
  CHECK_THROWS_WITH(geometry::parse_part("sphere:1,2,3", 3), doctest::Contains("expected sphere:cx,cy,cz,r (4 numbers), got 3"));
  CHECK_THROWS_WITH(geometry::parse_part("sphere:1,2,3,-1", 3), doctest::Contains("the radius must be positive"));
  CHECK_THROWS_WITH(geometry::parse_part("torus:0,0,0,1,2", 3), doctest::Contains("must exceed the tube radius"));
  CHECK_THROWS_WITH(geometry::parse_part("box:1,0,0,1,0,1", 3), doctest::Contains("x0 < x1"));
  CHECK_THROWS_WITH(geometry::parse_part("sphere:1,2,3", 2), doctest::Contains("a 2D geometry is circle"));
  CHECK_THROWS_WITH(geometry::parse_part("cone:1", 3), doctest::Contains("expected sphere:, torus:, box:"));
  CHECK_THROWS_WITH(geometry::parse_part("circle:1,x,3", 2), doctest::Contains("is not a finite number"));
  CHECK_THROWS_AS(geometry::parse_part("/nonexistent/part.stl", 3), std::runtime_error);
}

TEST_CASE("cut_by_surface: a cell the surface passes within, and cells wholly inside or outside") {
  geometry::Solid s;
  s.add(geometry::Sphere{{0, 0, 0}, 2});
  auto square = [](double x0, double y0) {
    CornerPoints<2> c;
    for (int k = 0; k < 4; ++k) c[k] = Point<2>(x0 + (k & 1), y0 + ((k >> 1) & 1));
    return c;
  };
  CHECK(geometry::cut_by_surface<2>(s, square(1.5, -0.5)));   // straddles x = 2
  CHECK_FALSE(geometry::cut_by_surface<2>(s, square(-0.5, -0.5)));  // inside, centre 2 from the surface
  CHECK_FALSE(geometry::cut_by_surface<2>(s, square(4, 4)));
}
