// numerics/cube.hpp: Cube<D> topology recomputed from geometry (the
// literal tables it replaces are derived here, not typed in).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <vector>

#include "common/numerics/cube.hpp"

using namespace pillow;
template <int D>
void check_facets() {
  using C = Cube<D>;
  for (int f = 0; f < C::facets; ++f) {
    std::vector<int> expected;
    for (int c = 0; c < C::corners; ++c)
      if (C::coordinate(c, C::facet_axis(f)) == C::facet_side(f)) expected.push_back(c);
    REQUIRE(static_cast<int>(expected.size()) == C::corners_per_facet);
    for (int k = 0; k < C::corners_per_facet; ++k) {
      CHECK(C::facet_corner(f, k) == expected[k]);
      CHECK(C::position_in_facet(f, expected[k]) == k);
      CHECK(C::on_facet(f, expected[k]));
    }
    CHECK(C::opposite_facet(C::opposite_facet(f)) == f);
    CHECK(C::facet_axis(C::opposite_facet(f)) == C::facet_axis(f));
    CHECK(C::facet_side(C::opposite_facet(f)) != C::facet_side(f));
    // Induced orientation: sign of det[outward normal, tangents of the
    // remaining axes in increasing order].
    Eigen::Matrix<double, D, D> m = Eigen::Matrix<double, D, D>::Zero();
    m(C::facet_axis(f), 0) = C::facet_side(f) ? 1 : -1;
    int col = 1;
    for (int a = 0; a < D; ++a)
      if (a != C::facet_axis(f)) m(a, col++) = 1;
    CHECK(C::facet_orientation(f) == (m.determinant() > 0 ? 1 : -1));
  }
}

TEST_CASE("Cube<D>: facets, facet corners and orientations follow from the bit rule") {
  check_facets<2>();
  check_facets<3>();
}

TEST_CASE("Cube<D>: neighbours differ in exactly one coordinate") {
  for (int c = 0; c < 8; ++c)
    for (int d = 0; d < 3; ++d) {
      const int n = Cube<3>::neighbour(c, d);
      for (int e = 0; e < 3; ++e) CHECK((Cube<3>::coordinate(n, e) != Cube<3>::coordinate(c, e)) == (e == d));
    }
}
