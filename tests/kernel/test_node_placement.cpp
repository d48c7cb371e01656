// kernel/node_placement.hpp: on an undistorted grid the structured step
// halves every Ω_URZ element exactly; a step that would collapse an element
// is shortened until every corner is valid; a grid plane the S cells share is kept.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "common/kernel/pillow.hpp"
#include "common/kernel/shrink_set.hpp"
#include "kernel_fixtures.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;

namespace {
/// Pillow S = the given cells as one shrink set of pass X1, pair {first, first + 1}.
template <int D>
PillowResult pillow_cells(Mesh<D>& m, const std::vector<Index<D>>& cells, int first) {
  Marks marks;
  ShrinkSet s;
  s.pair = SlicePair{0, first, 2};
  s.elements = elements_of<D>(m, cells, marks);
  s.surface = pillow_surface(m, s.elements, marks, s.pair);
  return pillow::pillow(m, s, 0, PlacementOptions{});
}
}  // namespace

TEST_CASE("placement's structured step halves a 2x2 block of quads exactly, the search keeps it valid") {
  Mesh<2> m = grid_mesh<2>({4, 4});
  Marks marks;
  const auto s = elements_of<2>(m, {{1, 1}, {2, 1}, {1, 2}, {2, 2}}, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 0, 2});
  const SurfaceCones<2> cones = surface_cones(m, f);
  const auto steps = structured_steps(m, s, f, cones, cell_fixed_axes(m, s, cones));
  // At rho = 1/2 every node of F moves half a cell toward the block's inside:
  // corners diagonally, edge nodes straight in.
  for (std::size_t i = 0; i < cones.nodes.size(); ++i) {
    const Point<2> p = m.param(cones.nodes[i]);
    Point<2> want;
    for (int d = 0; d < 2; ++d) want[d] = p[d] == 1 ? 1 : p[d] == 3 ? -1 : 0;
    CHECK(steps[i].isApprox(want));
  }
  ShrinkSet set;
  set.pair = SlicePair{0, 0, 2};
  set.elements = s;
  set.surface = f;
  const PillowResult r = pillow::pillow(m, set, 0, PlacementOptions{});
  CHECK(r.invalid_elements == 0);
  CHECK(r.duplicated_nodes == 8);
  for (ElementId e = 0; e < m.element_count(); ++e) CHECK(scaled_jacobian<2>(corner_points(m, e)) >= kMinScaledCorner);
  for (ElementId e : s) {  // each shrunk element keeps its centroid in its cell
    Point<2> c = Point<2>::Zero();
    for (NodeId n : m.element(e)) c += m.param(n) / 4;
    const Index<2> cell = m.grid().cell_index(m.info(e).cell);
    for (int d = 0; d < 2; ++d) CHECK((c[d] > cell[d] && c[d] < cell[d] + 1));
  }
}

TEST_CASE("placement of a single cell: the half step would collapse it, the halvings keep every corner valid") {
  Mesh<3> m = grid_mesh<3>({3, 3, 3});
  const PillowResult r = pillow_cells<3>(m, {{1, 1, 1}}, 0);
  CHECK(r.invalid_elements == 0);
  for (ElementId e = 0; e < m.element_count(); ++e) CHECK(scaled_jacobian<3>(corner_points(m, e)) >= kMinScaledCorner);
  // The shrunk cell stays strictly inside its original cell.
  const ElementId inner = m.elements_of_cell(m.grid().cell_id({1, 1, 1})).front();
  for (NodeId n : m.element(inner))
    for (int d = 0; d < 3; ++d) CHECK((m.param(n)[d] > 1 && m.param(n)[d] < 2));
}

TEST_CASE("cell-fixed axes: a duplicate between S cells on both sides of a grid plane keeps to it") {
  Mesh<2> m = grid_mesh<2>({4, 4});
  Marks marks;
  const auto s = elements_of<2>(m, {{1, 1}, {2, 1}}, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 0, 2});
  const SurfaceCones<2> cones = surface_cones(m, f);
  const auto fixed = cell_fixed_axes(m, s, cones);
  const int middle = cones.slot(static_cast<NodeId>(m.grid().node_id({2, 1})));
  REQUIRE(middle >= 0);
  CHECK(fixed[static_cast<std::size_t>(middle)] == 0b01u);  // x = 2 is shared by both cells
  const auto steps = structured_steps(m, s, f, cones, fixed);
  CHECK(steps[static_cast<std::size_t>(middle)].isApprox(Point<2>(0, 1)));  // straight up, along the plane
}

TEST_CASE("placement's repair of the low elements: a ball of radius 4 as placed reaches 0.2, every claim holding") {
  // Issue 14's bound before smoothing. Before the repair (node_placement.hpp
  // step 4) moved the nodes earlier pillows placed, the worst corners sat on
  // such nodes and the ball of radius 4 stopped at 0.118 (24^3).
  const StructuredGrid<3> grid({12, 12, 12});
  UniformRefinementZone<3> z(grid.extents());
  for (std::int64_t c = 0; c < grid.cell_count(); ++c) {
    const Index<3> i = grid.cell_index(c);
    double r2 = 0;
    for (int d = 0; d < 3; ++d) r2 += (i[d] + 0.5 - 6) * (i[d] + 0.5 - 6);
    if (r2 <= 16) z.set(i, true);
  }
  // Step 6 (the patches) is left out of both: from the unrepaired placement it reaches 0.525 on its own, from the
  // repaired one 0.5005 (the worst elements differ, and each patch step stops at its own).
  RefinementOptions with, without;
  with.placement.final_patches = without.placement.final_patches = false;
  without.placement.repair_sweeps = 0;
  const check::CheckedRefinement<3> repaired = check::refine_and_check(grid, z, with);
  const check::CheckedRefinement<3> unrepaired = check::refine_and_check(grid, z, without);
  for (const auto* r : {&repaired, &unrepaired}) {
    const check::Report* failure = r->first_failure();
    CHECK_MESSAGE(failure == nullptr, (failure ? failure->first : std::string()));
    CHECK(r->result.mesh.element_count() == repaired.result.mesh.element_count());
  }
  const double q_with = min_sj(repaired.result.mesh), q_without = min_sj(unrepaired.result.mesh);
  CAPTURE(q_with);
  CAPTURE(q_without);
  CHECK(q_with >= 0.4);
  CHECK(q_without < 0.2);
}

TEST_CASE("placement's final repair (step 5) never lowers the minimum, and lifts scattered selections") {
  // Scattered selections, 5-30 % of a 9^3 grid's cells from a fixed stream:
  // with the final repair, neither the lowest scaled corner Jacobian nor
  // Verdict's (a hex's centre too) is below what the pillows left
  // (repair_keeps_lowest), nor is any edge shorter, every claim holds, and on
  // one the minimum rises.
  std::uint64_t state = 20261217;
  auto next = [&state] {  // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const StructuredGrid<3> grid({9, 9, 9});
  int lifted = 0;
  for (int percent : {5, 10, 20, 30}) {
    UniformRefinementZone<3> z(grid.extents());
    for (std::int64_t c = 0; c < grid.cell_count(); ++c) z.set(c, next() % 100 < static_cast<std::uint64_t>(percent));
    RefinementOptions on, off;
    off.placement.final_repair = false;
    const check::CheckedRefinement<3> with = check::refine_and_check(grid, z, on);
    const check::CheckedRefinement<3> without = check::refine_and_check(grid, z, off);
    for (const auto* r : {&with, &without}) {
      const check::Report* failure = r->first_failure();
      CHECK_MESSAGE(failure == nullptr, (failure ? failure->first : std::string()));
    }
    const double q_with = min_sj(with.result.mesh), q_without = min_sj(without.result.mesh);
    const double v_with = min_verdict_sj(with.result.mesh), v_without = min_verdict_sj(without.result.mesh);
    CAPTURE(percent);
    CAPTURE(q_with);
    CAPTURE(q_without);
    CAPTURE(v_with);
    CAPTURE(v_without);
    CHECK(q_with >= q_without);
    CHECK(v_with >= v_without);
    CHECK(shortest_edge(with.result.mesh) >= shortest_edge(without.result.mesh));
    lifted += q_with > q_without + 1e-3;
  }
  CHECK(lifted >= 1);  // measured: 30 % 0.187 -> 0.349; 5-20 % unchanged (their edges may not shorten)
}
