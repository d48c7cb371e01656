// check/jacobian.hpp: claim C5 fails on a pushed node.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("C5 fails on an element with a node pushed through its opposite face") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  const ElementId e = r.mesh.elements_of_cell(grid666().cell_id({0, 0, 0})).front();
  const NodeId n = r.mesh.element(e)[0];
  r.mesh.place(n, Point<3>(1.5, 0.5, 0.5));  // corner 0 pushed past the element's far side
  const auto rep = check::positive_jacobians(r.mesh);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "element " + std::to_string(e) + " (in cell (0,0,0))"));
}

// Issue 14: C5 includes the hex centre (Verdict's principal axes). This hex,
// found by a random search, has all eight corner determinants positive
// (the smallest 0.06) and a negative one at its centre (-0.0034).
TEST_CASE("C5 fails on a hex whose corners are positive and whose centre is not") {
  const std::array<Point<3>, 8> x{Point<3>(-0.101169, 0.656605, -0.501035), Point<3>(0.291872, 0.367995, 0.596482),
                                  Point<3>(-0.757995, 1.314488, 0.361713), Point<3>(0.17545, 0.046216, 0.608479),
                                  Point<3>(-0.228707, 0.491029, 0.136801), Point<3>(0.997489, 0.316794, 1.272668),
                                  Point<3>(-0.645674, 0.939515, 1.092947), Point<3>(1.584675, 0.965854, 0.502332)};
  Mesh<3> m(std::make_shared<const StructuredGrid<3>>(Index<3>{1, 1, 1}));
  for (int c = 0; c < 8; ++c) m.move_physical(m.element(0)[c], x[c]);
  const CornerPoints<3> corners = corner_points(m, 0);
  for (int c = 0; c < 8; ++c) CHECK(corner_determinant<3>(corners, c) > 0);
  const auto rep = check::positive_jacobians(m);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "at its centre"));
}
