// smooth/smoothing_problem.hpp: the boundary rule (a node on one flat
// boundary plane slides in it; on an edge, a corner or a side that is not
// flat it stays), the scopes, the edge floors and the centroid rule.
#include <doctest/doctest.h>

#include <memory>

#include "common/smooth/smoothing_problem.hpp"

using namespace pillow;

TEST_CASE("smoothing problem: the boundary rule and the scopes on a uniform grid") {
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{3, 3, 3});
  const Mesh<3> mesh(grid);
  const SmoothingProblem<3> all = smoothing_problem(mesh, SmoothScope::All);
  auto free_of = [&](const Index<3>& n) { return all.free[static_cast<std::size_t>(grid->node_id(n))]; };
  CHECK(free_of({1, 1, 1}) == 0b111u);  // interior
  CHECK(free_of({0, 1, 2}) == 0b110u);  // on x = 0: slides in it
  CHECK(free_of({3, 0, 1}) == 0u);      // on an edge
  CHECK(free_of({0, 0, 0}) == 0u);      // a corner
  const SmoothingProblem<3> created = smoothing_problem(mesh, SmoothScope::Created);
  for (unsigned f : created.free) CHECK(f == 0u);  // nothing was created
  for (double floor : all.edge_floor) CHECK(floor == doctest::Approx(kEdgeFloor * 1.0));
  for (char keep : all.keep_in_cell) CHECK(keep);
  CHECK(all.global_min() == doctest::Approx(1.0));
  CHECK(all.shortest_edge(static_cast<NodeId>(grid->node_id({1, 1, 1}))) == doctest::Approx(1.0));
}

TEST_CASE("smoothing problem: a side that is not flat holds its nodes") {
  // Lift the node (1, 2) of the top side y = 2: that side is no longer a plane.
  std::vector<Point<2>> nodes;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) nodes.emplace_back(i, j + (i == 1 && j == 2 ? 0.2 : 0.0));
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{2, 2}, nodes);
  CHECK(flat_side(*grid, 0, 0));
  CHECK_FALSE(flat_side(*grid, 1, 1));
  const Mesh<2> mesh(grid);
  const SmoothingProblem<2> p = smoothing_problem(mesh, SmoothScope::All);
  CHECK(p.free[static_cast<std::size_t>(grid->node_id({1, 2}))] == 0u);
  CHECK(p.free[static_cast<std::size_t>(grid->node_id({0, 1}))] == 0b10u);
}
