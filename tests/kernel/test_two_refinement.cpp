// kernel/two_refinement.hpp: the passes' records and their options' checks.
#include <doctest/doctest.h>

#include "common/kernel/two_refinement.hpp"

using namespace pillow;

TEST_CASE("two-refinement of a 2x2x2 box: three passes, two pairs each, every cell of the box 8 elements") {
  const StructuredGrid<3> grid({8, 8, 8});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({3, 3, 3}, {5, 5, 5}, true);  // layers 3, 4: two pairs on every axis
  const RefinementResult<3> r = two_refine(grid, z, RefinementOptions{});
  REQUIRE(r.passes.size() == 3);
  for (const PassRecord& p : r.passes) CHECK(p.pairs_processed == 2);
  CHECK(r.pairs.size() == 6);
  CHECK(r.passes[2].rule == RefinementRule::C);  // Alternative D
  for (std::int64_t c : z.cells()) CHECK(r.mesh.elements_of_cell(c).size() == 8);
  CHECK(r.ever_in_shrink_set[static_cast<std::size_t>(grid.cell_id({0, 0, 0}))] == 0);
  CHECK(r.invalid_after_placement == 0);
  int added = 0;
  for (const PairRecord& p : r.pairs) added += p.surface_faces;
  CHECK(r.mesh.element_count() == grid.cell_count() + added);
}

TEST_CASE("pass axes: any subset in any order, no axis twice, offsets 0 or 1") {
  RefinementOptions o;
  CHECK(pass_axes<3>(o) == std::vector<int>{0, 1, 2});
  o.axes = {2, 0};
  CHECK(pass_axes<3>(o) == std::vector<int>{2, 0});
  o.axes = {1, 1};
  CHECK_THROWS_WITH(pass_axes<3>(o), doctest::Contains("pass axis 2 is given twice"));
  o.axes = {3};
  CHECK_THROWS_WITH(pass_axes<3>(o), doctest::Contains("not an axis of a 3D grid"));
  o.axes = {};
  o.pair_offset = 2;
  CHECK_THROWS_WITH(pass_axes<2>(o), doctest::Contains("pair offset must be 0 or 1"));
}
