// check/parametric.hpp: centroids in cells and facets on domain planes, in
// the grid's index space.
#include <doctest/doctest.h>

#include <memory>

#include "common/check/parametric.hpp"

using namespace pillow;

TEST_CASE("parametric predicates: a centroid in its cell, a facet on a domain plane") {
  const Mesh<2> m(std::make_shared<const StructuredGrid<2>>(Index<2>{3, 2}));
  const CornerPoints<2> u = check::parametric_corners(m, 4);  // cell (1, 1)
  CHECK(check::centroid_in_cell<2>(u, {1, 1}));
  CHECK_FALSE(check::centroid_in_cell<2>(u, {0, 1}));
  int axis = -1, side = -1;
  CHECK(check::on_one_domain_plane(m, m.facet_nodes(4, Cube<2>::facet(1, 1)), 0.0, axis, side));
  CHECK(axis == 1);
  CHECK(side == 1);
  CHECK_FALSE(check::on_one_domain_plane(m, m.facet_nodes(4, Cube<2>::facet(0, 0)), 0.0, axis, side));
}
