// kernel/mesh.hpp: a grid as a mesh, facets across elements, node
// replacement with its incidence, and the grid shared with the mesh.
#include <doctest/doctest.h>

#include "common/kernel/mesh.hpp"
#include "kernel_fixtures.hpp"

using namespace pillow;
using pillow_test::grid_mesh;

TEST_CASE("mesh of a grid: elements, incidence, facets across") {
  const Mesh<3> m = grid_mesh<3>({2, 1, 1});
  REQUIRE(m.element_count() == 2);
  CHECK(m.node_count() == 12);
  CHECK(m.elements_of_cell(1) == std::vector<ElementId>{1});
  // Element 0's +x facet is element 1's -x facet; its -x facet is on the boundary.
  const auto across = m.across(0, Cube<3>::facet(0, 1));
  REQUIRE(across.has_value());
  CHECK(across->element == 1);
  CHECK(across->facet == Cube<3>::facet(0, 0));
  CHECK_FALSE(m.across(0, Cube<3>::facet(0, 0)).has_value());
  CHECK(m.facet_with_nodes(1, m.facet_nodes(0, Cube<3>::facet(0, 1))) == Cube<3>::facet(0, 0));
  CHECK(m.facet_with_nodes(1, m.facet_nodes(0, Cube<3>::facet(0, 0))) == -1);
  CHECK(m.layer(1, 0) == 1);
  CHECK(m.elements_of_node(m.element(0)[1]).size() == 2);  // a node on the shared facet
}

TEST_CASE("mesh: a new node is placed through the grid, replace_node keeps the incidence") {
  Mesh<2> m = grid_mesh<2>({2, 2});
  const NodeId shared = m.element(0)[3];  // the grid's centre node (1, 1)
  REQUIRE(m.elements_of_node(shared).size() == 4);
  const NodeId copy = m.add_node(Point<2>(0.75, 0.75));
  CHECK(m.x(copy) == Point<2>(0.75, 0.75));
  m.replace_node(0, shared, copy);
  CHECK(m.element(0)[3] == copy);
  CHECK(m.elements_of_node(shared).size() == 3);
  CHECK(m.elements_of_node(copy) == std::vector<ElementId>{0});
  m.place(copy, Point<2>(0.5, 0.5));
  CHECK(m.param(copy) == Point<2>(0.5, 0.5));
  const ElementId e = m.add_element(m.element(0), ElementInfo{3, 1, 0xff, 0});
  CHECK(m.elements_of_cell(3).back() == e);
  CHECK(corner_points(m, e)[3] == Point<2>(0.5, 0.5));
}

TEST_CASE("mesh: the grid lives as long as a mesh that uses it") {
  std::shared_ptr<const StructuredGrid<2>> grid = std::make_shared<const StructuredGrid<2>>(Index<2>{3, 3});
  Mesh<2> m(grid);
  grid.reset();  // the caller lets go: the mesh still holds it
  CHECK(m.grid().cell_count() == 9);
  CHECK(m.shared_grid().use_count() == 1);
}
