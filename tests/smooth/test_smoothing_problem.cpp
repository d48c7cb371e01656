// smooth/smoothing_problem.hpp: the boundary rule (a node on one flat
// boundary plane slides in it; on a side that is not flat it slides within
// its planar facet of the original boundary; on an edge, a corner, a crease
// or a curved facet it stays), the scopes, the edge floors and the centroid rule.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>

#include "common/check/external/check_refinement.hpp"
#include "common/check/smoothing.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "common/smooth/smoothing_problem.hpp"
#include "support/region_case.hpp"

using namespace pillow;
using pillow_test::RegionCase;
using pillow_test::Warp;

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

TEST_CASE("smoothing problem: a side that is not flat holds its grid nodes") {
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

TEST_CASE("smoothing problem: a node on a curved side slides within its planar facet of the original boundary") {
  // Cells along the outer side r = 2 of a cylindrical shell, and a few inside: the transition elements at that
  // side have nodes inside its facets (planar: each spans two straight lines of the cylinder).
  RegionCase<3> rc;
  rc.extents = {6, 6, 3};
  rc.warp = Warp::CylindricalShell;
  rc.selected.assign(static_cast<std::size_t>(rc.cell_count()), 0);
  for (const Index<3>& c : {Index<3>{5, 2, 1}, Index<3>{5, 3, 1}, Index<3>{4, 1, 0}, Index<3>{2, 4, 2}})
    rc.selected[static_cast<std::size_t>(c[0] + 6 * (c[1] + 6 * c[2]))] = 1;
  const auto grid = std::make_shared<const StructuredGrid<3>>(rc.grid());
  const UniformRefinementZone<3> z = rc.zone();
  REQUIRE_FALSE(flat_side(*grid, 0, 1));
  REQUIRE(planar_side(*grid, 1, 1));  // theta = pi/2: x = 0
  REQUIRE_FALSE(planar_side(*grid, 0, 1));
  Mesh<3> mesh = two_refine(grid, z, RefinementOptions{}).mesh;
  const SmoothingProblem<3> p = smoothing_problem(mesh, SmoothScope::All);
  int sliding = 0;
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    const Point<3>& u = mesh.param(n);
    const unsigned slide = p.slide[static_cast<std::size_t>(n)];
    CAPTURE(n);
    CHECK((slide == 0 || p.free[static_cast<std::size_t>(n)] == 0));
    int sides = 0, curved = -1;  // r = 1, r = 2 and theta = pi/2 (x = 0) are not flat sides here
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid->on_boundary(u, a, side)) {
          ++sides;
          if (!flat_side(*grid, a, side)) curved = a;
        }
    if (sides != 1 || curved < 0) {
      CHECK(slide == 0u);  // inside, on a flat side, an edge or a corner: the flat rule
      continue;
    }
    CHECK(p.free[static_cast<std::size_t>(n)] == 0u);
    // The side theta = pi/2 is the plane x = 0: its nodes slide anywhere on it (every tangent axis, its grid
    // nodes too); r = 1 and r = 2 are not planes: never across a crease of theirs.
    const bool plane = curved == 1;
    CHECK(p.whole_side[static_cast<std::size_t>(n)] == (plane ? 1 : 0));
    for (int a = 0; a < 3; ++a)
      if (a == curved || (!plane && std::floor(u[a]) == u[a])) CHECK(((slide >> a) & 1u) == 0u);
    if (plane) CHECK(slide == 0b101u);
    sliding += u[0] == 6 && slide != 0;
  }
  REQUIRE(sliding > 0);
  // A facet that is not planar holds its nodes: lift grid node (3, 3, 2) of a uniform 6 x 6 x 2 grid's top side,
  // so that the four facets around it are not planar and the others are.
  std::vector<Point<3>> lifted;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 6; ++j)
      for (int i = 0; i <= 6; ++i) lifted.emplace_back(i, j, k + (i == 3 && j == 3 && k == 2 ? 0.3 : 0.0));
  const auto lgrid = std::make_shared<const StructuredGrid<3>>(Index<3>{6, 6, 2}, lifted);
  REQUIRE_FALSE(flat_side(*lgrid, 2, 1));
  UniformRefinementZone<3> lz(lgrid->extents());
  for (const Index<3>& c : {Index<3>{0, 0, 1}, Index<3>{2, 2, 1}, Index<3>{5, 4, 1}}) lz.set(lgrid->cell_id(c), true);
  const Mesh<3> lmesh = two_refine(lgrid, lz, RefinementOptions{}).mesh;
  const SmoothingProblem<3> lp = smoothing_problem(lmesh, SmoothScope::All);
  int near = 0, far = 0;
  for (NodeId n = 0; n < lmesh.node_count(); ++n) {
    const Point<3>& u = lmesh.param(n);
    if (u[2] != 2 || u[0] == 0 || u[0] == 6 || u[1] == 0 || u[1] == 6) continue;
    CAPTURE(u.transpose());
    if (u[0] > 2 && u[0] < 4 && u[1] > 2 && u[1] < 4) {
      CHECK(lp.slide[static_cast<std::size_t>(n)] == 0u);  // inside a facet at the lifted node
      ++near;
    } else if (std::floor(u[0]) != u[0] && std::floor(u[1]) != u[1] && (u[0] > 4 || u[0] < 2 || u[1] > 4 || u[1] < 2)) {
      far += lp.slide[static_cast<std::size_t>(n)] != 0;  // inside a planar facet
    }
  }
  CHECK(near > 0);
  CHECK(far > 0);
  // The default smoothing moves some of them, each within its facet (or side) and onto the map of its parameters, and
  // the mesh passes S1 and `pillowref check`.
  const std::vector<Point<3>> before = mesh.points();
  std::vector<Point<3>> params_before;
  for (NodeId n = 0; n < mesh.node_count(); ++n) params_before.push_back(mesh.param(n));
  SmoothOptions o;
  o.scope = SmoothScope::All;
  smooth(mesh, o);
  int moved = 0;
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    const unsigned slide = p.slide[static_cast<std::size_t>(n)];
    if (!slide || mesh.x(n) == before[static_cast<std::size_t>(n)]) continue;
    ++moved;
    const Point<3>& u = mesh.param(n);
    const Point<3>& u0 = params_before[static_cast<std::size_t>(n)];
    CAPTURE(n);
    CHECK((mesh.x(n) - grid->map(u)).norm() <= 1e-12);
    for (int a = 0; a < 3; ++a) {
      const bool plane = p.whole_side[static_cast<std::size_t>(n)] != 0;
      CHECK(u[a] >= (plane ? 0.0 : std::floor(u0[a])));
      CHECK(u[a] <= (plane ? rc.extents[a] : std::floor(u0[a]) + 1));
      if (((slide >> a) & 1u) == 0u) CHECK(u[a] == u0[a]);
    }
  }
  CHECK(moved > 0);
  const check::Report s1 = check::smoothing_preserved(before, mesh);
  CHECK_MESSAGE(s1.ok, s1.first);
  const auto ext = check::check_refinement(mesh, z);
  CHECK_MESSAGE(ext.ok(), check::to_text(ext));
}
