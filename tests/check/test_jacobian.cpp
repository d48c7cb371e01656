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
