// check/geometry.hpp: claim C6 fails when a boundary node or an element moves off.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("C6 fails when a boundary node leaves the boundary, or a selected cell's element leaves its cell") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  CHECK(check::geometry_preserved(r.mesh, z).ok);
  auto moved = r;
  moved.mesh.place(0, Point<3>(0.1, 0.0, 0.0));  // the domain's corner node slides off the plane x = 0
  const auto rep = check::geometry_preserved(moved.mesh, z);
  CHECK_FALSE(rep.ok);
  CHECK((mentions(rep, "does not lie on a domain boundary plane") || mentions(rep, "the boundary moved")));
  // Shift every node of one Ω_URZ element by a whole cell: its centroid leaves the cell.
  auto shifted = r;
  const ElementId e = shifted.mesh.elements_of_cell(grid666().cell_id({2, 2, 2})).front();
  const auto elements = shifted.mesh.element(e);
  Mesh<3>::Corners moved_corners = elements;
  for (NodeId& n : moved_corners) n = shifted.mesh.add_node(shifted.mesh.param(n) + Point<3>(1.0, 0, 0));
  shifted.mesh.add_element(moved_corners, shifted.mesh.info(e));
  CHECK(mentions(check::geometry_preserved(shifted.mesh, z), "the Ω_URZ cell it descends from"));
}
