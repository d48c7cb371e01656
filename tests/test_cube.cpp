// Cube<D> topology recomputed from geometry (the literal tables it replaces
// are derived here, not typed in), and the VTK corner permutation checked
// against the VTK documentation's corner coordinates.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "common/io/vertex_order.hpp"
#include "common/numerics/corner_jacobian.hpp"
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

TEST_CASE("VTK order: the permutation lands on the documented VTK_HEXAHEDRON and VTK_QUAD corners") {
  // VTK file formats, linear cells: hexahedron points 0..7 at
  // (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1).
  const int vtk_hex[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const auto p3 = corner_of_format_vertex<3>(VertexOrder::Vtk);
  for (int v = 0; v < 8; ++v)
    for (int d = 0; d < 3; ++d) CHECK(Cube<3>::coordinate(p3[v], d) == vtk_hex[v][d]);
  const auto p2 = corner_of_format_vertex<2>(VertexOrder::Vtk);
  for (int v = 0; v < 4; ++v)
    for (int d = 0; d < 2; ++d) CHECK(Cube<2>::coordinate(p2[v], d) == vtk_hex[v][d]);
  const auto q3 = format_vertex_of_corner<3>(VertexOrder::Vtk);
  for (int c = 0; c < 8; ++c) CHECK(p3[q3[c]] == c);
}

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
