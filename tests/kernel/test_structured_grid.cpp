// kernel/structured_grid.hpp: cell and node ids, the parametric-to-physical
// map (the identity on the uniform grid, bilinear inside a cell of a graded
// one), the corners of a cell, and the refusals of bad sizes.
#include <doctest/doctest.h>

#include "common/kernel/structured_grid.hpp"

using namespace pillow;

TEST_CASE("structured grid: ids, parameters and the uniform map") {
  const StructuredGrid<3> g({3, 2, 4});
  CHECK(g.cell_count() == 24);
  CHECK(g.node_count() == 4 * 3 * 5);
  CHECK(g.cell_id({2, 1, 3}) == 2 + 3 * (1 + 2 * 3));
  CHECK(g.cell_index(g.cell_id({2, 1, 3})) == Index<3>{2, 1, 3});
  CHECK(g.node_index_to_param(g.node_id({3, 2, 4})) == Point<3>(3, 2, 4));
  CHECK(g.map(Point<3>(0.25, 1.5, 3.75)) == Point<3>(0.25, 1.5, 3.75));
  CHECK(g.contains_cell({0, 0, 0}));
  CHECK_FALSE(g.contains_cell({3, 0, 0}));
  CHECK(g.on_boundary(Point<3>(0, 1, 1), 0, 0));
  CHECK(g.on_boundary(Point<3>(1, 2, 1), 1, 1));
  CHECK_FALSE(g.on_boundary(Point<3>(1, 1.5, 1), 1, 1));
}

TEST_CASE("structured grid: a graded grid maps bilinearly inside each cell") {
  // x_i = i^2, y_j = 2 j: cell (1, 0) spans x in [1, 4], y in [0, 2].
  std::vector<Point<2>> nodes;
  for (int j = 0; j <= 1; ++j)
    for (int i = 0; i <= 2; ++i) nodes.emplace_back(i * i, 2.0 * j);
  const StructuredGrid<2> g({2, 1}, nodes);
  CHECK_FALSE(g.uniform());
  CHECK(g.map(Point<2>(1.5, 0.5)).isApprox(Point<2>(2.5, 1.0)));
  CHECK(g.map(Point<2>(2, 1)).isApprox(Point<2>(4, 2)));
  const CornerPoints<2> x = grid_cell_corners(g, g.cell_id({1, 0}));
  CHECK(x[0] == Point<2>(1, 0));
  CHECK(x[1] == Point<2>(4, 0));
  CHECK(x[3] == Point<2>(4, 2));
}

TEST_CASE("structured grid: extents below one, too many nodes and the wrong node count are refused") {
  CHECK_THROWS_WITH(StructuredGrid<2>({0, 3}), doctest::Contains("axis 1 must be at least 1"));
  CHECK_THROWS_WITH(StructuredGrid<3>({400, 400, 400}), doctest::Contains("grid is too large"));
  CHECK_THROWS_WITH(StructuredGrid<2>({1, 1}, std::vector<Point<2>>(3)), doctest::Contains("expected 4 node coordinates, got 3"));
}
