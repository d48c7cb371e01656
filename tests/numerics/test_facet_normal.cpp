// numerics/facet_normal.hpp: corner and mean normals of facets whose normals
// are known: the faces of the unit cube, a tilted quad, the edges of a square.
#include <doctest/doctest.h>

#include <cmath>

#include "common/numerics/cube.hpp"
#include "common/numerics/facet_normal.hpp"

using namespace pillow;

namespace {
template <int D>
FacetPoints<D> unit_facet(int f) {
  FacetPoints<D> p;
  for (int k = 0; k < Cube<D>::corners_per_facet; ++k) {
    const int c = Cube<D>::facet_corner(f, k);
    for (int d = 0; d < D; ++d) p[k][d] = Cube<D>::coordinate(c, d);
  }
  return p;
}
}  // namespace

TEST_CASE("facet normals of the unit cube and square lie along the facet's axis") {
  for (int f = 0; f < Cube<3>::facets; ++f) {
    const auto p = unit_facet<3>(f);
    const Point<3> mean = facet_mean_normal<3>(p);
    CHECK(mean.norm() == doctest::Approx(2.0));  // the diagonals of a unit square are sqrt(2) long and orthogonal
    CHECK(std::abs(mean[Cube<3>::facet_axis(f)]) == doctest::Approx(2.0));
    for (int k = 0; k < 4; ++k) {
      const Point<3> n = facet_corner_normal<3>(p, k);
      CHECK(std::abs(n[Cube<3>::facet_axis(f)]) == doctest::Approx(1.0));
      CHECK(std::abs(n.dot(mean)) == doctest::Approx(2.0));  // parallel to the mean; the caller orients it
    }
  }
  for (int f = 0; f < Cube<2>::facets; ++f) {
    const Point<2> n = facet_mean_normal<2>(unit_facet<2>(f));
    CHECK(std::abs(n[Cube<2>::facet_axis(f)]) == doctest::Approx(1.0));
    CHECK(n[1 - Cube<2>::facet_axis(f)] == doctest::Approx(0.0));
  }
}

TEST_CASE("a non-planar facet: the corner normals differ, the mean is the diagonals' cross product") {
  FacetPoints<3> p{Point<3>(0, 0, 0), Point<3>(1, 0, 0), Point<3>(0, 1, 0), Point<3>(1, 1, 0.5)};
  CHECK(facet_corner_normal<3>(p, 0).isApprox(Point<3>(0, 0, 1)));
  // At corner 3: (p2 - p3) x (p1 - p3) = (-1, 0, -0.5) x (0, -1, -0.5).
  CHECK(facet_corner_normal<3>(p, 3).isApprox(Point<3>(-0.5, -0.5, 1)));
  CHECK(facet_mean_normal<3>(p).isApprox((p[3] - p[0]).cross(p[2] - p[1])));
}
