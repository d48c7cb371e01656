// numerics/direction_cone.hpp: the cone of valid directions on normals whose
// best direction is known: orthogonal pairs and triples, a cone that is
// empty (opposite normals), and a direction held on a domain plane.
#include <doctest/doctest.h>

#include <cmath>

#include "common/numerics/direction_cone.hpp"

using namespace pillow;

TEST_CASE("direction cone: the best direction of orthogonal normals is their diagonal") {
  const ConeCentre<2> c2 = cone_centre<2>({Point<2>(1, 0), Point<2>(0, 1)});
  CHECK(c2.direction.isApprox(Point<2>(1, 1).normalized(), 1e-6));
  CHECK(c2.margin == doctest::Approx(1 / std::sqrt(2.0)).epsilon(1e-6));
  const ConeCentre<3> c3 = cone_centre<3>({Point<3>(1, 0, 0), Point<3>(0, 1, 0), Point<3>(0, 0, 1)});
  CHECK(c3.direction.isApprox(Point<3>(1, 1, 1).normalized(), 1e-6));
  CHECK(c3.margin == doctest::Approx(1 / std::sqrt(3.0)).epsilon(1e-6));
  // One normal: the cone is the half-space, its centre the normal itself.
  CHECK(cone_centre<3>({Point<3>(0, 0, -1)}).direction.isApprox(Point<3>(0, 0, -1)));
}

TEST_CASE("direction cone: opposite normals leave no valid direction (a saddle)") {
  const ConeCentre<3> c = cone_centre<3>({Point<3>(1, 0, 0), Point<3>(-1, 0, 0), Point<3>(0, 1, 0)});
  // w = 0 is in the hull of {e_x, -e_x}: the cone has no interior (Gordan).
  CHECK(c.margin <= 1e-6);
  const ConeCentre<2> empty = cone_centre<2>({Point<2>(1, 0), Point<2>(-1, 0)});
  CHECK(empty.direction.norm() == 0);
  CHECK(empty.margin < 0);
}

TEST_CASE("direction cone: a duplicate held on a domain plane moves within it") {
  // Normals (1, 0, 1)/sqrt2 and (0, 1, 1)/sqrt2, z held: the best direction is (1, 1, 0)/sqrt2.
  const ConeCentre<3> c = cone_centre<3>({Point<3>(1, 0, 1).normalized(), Point<3>(0, 1, 1).normalized()}, 0b011);
  CHECK(c.direction[2] == 0);
  CHECK(c.direction.isApprox(Point<3>(1, 1, 0).normalized(), 1e-6));
}
