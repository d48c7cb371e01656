// kernel/two_refinement.hpp: the passes' records and their options' checks.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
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

TEST_CASE("three-refinement of one interior quad: 9 in the cell, 45 in all, by the passes' own counts") {
  // Pass X1, layer 2: S = the cell and its two node neighbours in the layer,
  // (2,1) and (2,3); F = 3 + 3 faces normal to X1 and 1 + 1 at the ends: 8.
  // Pass X2, layer 2: R = the cell's 3 elements, S adds (1,2) and (3,2): F =
  // 5 + 5 faces normal to X2 and 1 + 1 at the ends: 12. 25 + 8 + 12 = 45.
  const StructuredGrid<2> grid({5, 5});
  UniformRefinementZone<2> z(grid.extents());
  z.set_box({2, 2}, {3, 3}, true);
  RefinementOptions opt;
  opt.refinement = 3;
  const RefinementResult<2> r = two_refine(grid, z, opt);
  REQUIRE(r.passes.size() == 2);
  CHECK(r.passes[0].new_elements == 8);
  CHECK(r.passes[1].new_elements == 12);
  CHECK(r.mesh.element_count() == 45);
  CHECK(r.mesh.elements_of_cell(grid.cell_id({2, 2})).size() == 9);
  CHECK(r.refinement == 3);
  CHECK(r.invalid_after_placement == 0);
  // Every layer its own pair: three pairs processed per pass would mean two-refinement's pairs of two.
  for (const PairRecord& p : r.pairs) CHECK(p.pair.layers == 1);
}

TEST_CASE("three-refinement: an interior hex, a hex in a domain corner and one on a one-layer axis become 27") {
  for (const auto& [extents, lo] : {std::pair<Index<3>, Index<3>>{{5, 5, 5}, {2, 2, 2}},
                                    std::pair<Index<3>, Index<3>>{{4, 4, 4}, {0, 0, 0}},
                                    std::pair<Index<3>, Index<3>>{{3, 1, 4}, {2, 0, 3}}}) {
    const StructuredGrid<3> grid(extents);
    UniformRefinementZone<3> z(grid.extents());
    z.set_box(lo, {lo[0] + 1, lo[1] + 1, lo[2] + 1}, true);
    RefinementOptions opt;
    opt.refinement = 3;
    const RefinementResult<3> r = two_refine(grid, z, opt);
    CHECK(r.mesh.elements_of_cell(grid.cell_id(lo)).size() == 27);
    CHECK(r.invalid_after_placement == 0);
  }
}

TEST_CASE("refinement options: 2 or 3, and no pair offset with three-refinement") {
  RefinementOptions o;
  o.refinement = 4;
  CHECK_THROWS_WITH(pass_axes<3>(o), doctest::Contains("refinement 4: expected 2 or 3"));
  o.refinement = 3;
  o.pair_offset = 1;
  CHECK_THROWS_WITH(pass_axes<3>(o), doctest::Contains("three-refinement pillows every layer alone"));
}

TEST_CASE("C5 at the hex centre: the notch at the domain's edge that folded an element under A and B") {
  // Found by the nested-levels property (tests/property/property_nested.cpp) at
  // its level 2, and the same on a uniform grid in one level: every cell of a
  // 6x4x6 grid but a 2x4x2 notch at the edge x = 0, z = 6 (less two cells).
  // While placement judged corners only, A and B left a transition element in
  // cell (0,1,5) with all corners positive and a determinant of -0.0009 at its
  // centre (Verdict's); placement now keeps the centre valid too.
  const StructuredGrid<3> grid({6, 4, 6});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({0, 0, 0}, {6, 4, 6}, true);
  z.set_box({0, 0, 4}, {2, 4, 6}, false);
  z.set(Index<3>{1, 0, 4}, true);
  z.set(Index<3>{1, 0, 5}, true);
  for (Alternative a : {Alternative::A, Alternative::B, Alternative::C, Alternative::D}) {
    CAPTURE(to_char(a));
    RefinementOptions opt;
    opt.alternative = a;
    const check::Report c5 = check::positive_jacobians(two_refine(grid, z, opt).mesh);
    CHECK_MESSAGE(c5.ok, c5.first);
  }
}
