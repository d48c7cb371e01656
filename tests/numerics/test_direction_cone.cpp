// numerics/direction_cone.hpp: the cone of valid directions on normals whose
// best direction is known: orthogonal pairs and triples, a cone that is
// empty (opposite normals), and a direction held on a domain plane; cone_margin_below against cone_centre.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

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

namespace {
/// Unit normals around a random axis, spread up to `spread` radians from it (wider than pi/2: often no valid
/// direction), some repeated, as the faces of F at a node give them.
template <int D>
std::vector<Point<D>> random_normals(std::mt19937& random, double spread) {
  std::normal_distribution<double> gauss;
  std::uniform_int_distribution<int> count(1, 7);
  Point<D> axis;
  for (int a = 0; a < D; ++a) axis[a] = gauss(random);
  axis.normalize();
  std::vector<Point<D>> out;
  for (int i = count(random); i > 0; --i) {
    Point<D> v;
    for (int a = 0; a < D; ++a) v[a] = gauss(random);
    v -= v.dot(axis) * axis;  // a direction across the axis
    const double angle = std::uniform_real_distribution<double>(0, spread)(random);
    out.push_back((std::cos(angle) * axis + std::sin(angle) * v.normalized()).normalized());
    if (random() % 3 == 0) out.push_back(out.back());
  }
  return out;
}

template <int D>
void compare_margin_below(int draws) {
  std::mt19937 random(20261224 + D);
  int below = 0, above = 0;
  for (int i = 0; i < draws; ++i) {
    const auto normals = random_normals<D>(random, (i % 4 + 1) * 0.6);
    const unsigned free = i % 5 == 0 ? ((1u << D) - 1) & ~(1u << (i % D)) : (1u << D) - 1;
    for (double threshold : {0.05, 0.3, 0.8}) {
      const bool expected = cone_centre<D>(normals, free).margin < threshold;
      CHECK(cone_margin_below<D>(normals, free, threshold) == expected);
      (expected ? below : above) += 1;
    }
  }
  CHECK(below > draws / 4);  // both answers drawn often
  CHECK(above > draws / 4);
}
}  // namespace

TEST_CASE("direction cone: cone_margin_below answers as cone_centre's margin does, empty and narrow cones among them") {
  compare_margin_below<2>(400);
  compare_margin_below<3>(400);
}
