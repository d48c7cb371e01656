// smooth/smoothing_problem.hpp: the boundary rule (a node on one flat
// boundary plane slides in it; on an edge, a corner or a side that is not
// flat it stays), the scopes, the edge floors and the centroid rule.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>

#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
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
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    CHECK(all.home_cell[static_cast<std::size_t>(e)] == mesh.info(e).cell);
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

TEST_CASE("smoothing problem: an element that leans into a neighbour cell is kept there (its home cell)") {
  // 10 % of the cells of 8^3, scattered (a fixed stream): some transition
  // elements have their centroid in a neighbour of the cell they were made in
  // (70 of 3 779 here). `pillowref check` counts elements per cell by
  // centroid, so smoothing must keep each centroid where it is: a free one
  // could drift into an Ω_URZ cell, a 9th element there (found on random 10 %
  // of a cylindrical shell with 40 sweeps).
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{8, 8, 8});
  UniformRefinementZone<3> z(grid->extents());
  std::uint64_t s = 20261218;
  for (std::int64_t c = 0; c < grid->cell_count(); ++c) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    z.set(c, (s >> 33) % 100 < 10);
  }
  RefinementOptions opt;
  const auto refined = two_refine(*grid, z, opt);
  Mesh<3> mesh = refined.mesh;
  SmoothingProblem<3> p = smoothing_problem(mesh, SmoothScope::All);
  int leaning = 0;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const std::int64_t home = p.home_cell[static_cast<std::size_t>(e)];
    CAPTURE(e);
    REQUIRE(home >= 0);
    CHECK(p.depth_in_cell(p.centroid(e), home) > kCellMargin);
    if (home == mesh.info(e).cell) continue;
    ++leaning;
    CHECK(p.depth_in_cell(p.centroid(e), mesh.info(e).cell) <= kCellMargin);
    const Index<3> a = grid->cell_index(home), b = grid->cell_index(mesh.info(e).cell);
    for (int d = 0; d < 3; ++d) CHECK(std::abs(a[d] - b[d]) <= 1);
  }
  CHECK(leaning > 0);
  // Smoothing longer than the default keeps every centroid in its home cell.
  SmoothOptions o;
  o.scope = SmoothScope::All;
  o.iterations = 30;
  smooth(mesh, o);
  p.x = mesh.points();
  int left = 0;
  for (ElementId e = 0; e < mesh.element_count(); ++e) left += !p.centroid_in_cell(e);
  CHECK(left == 0);
}
