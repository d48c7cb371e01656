// check/claims.hpp: every claim holds on a correct refinement, and refine_and_check
// reports them all; the graded grid that once broke C5.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("every claim holds on a correct refinement, and refine_and_check reports all six and the external check") {
  const auto z = zone666();
  const auto c = check::refine_and_check(grid666(), z, RefinementOptions{});
  REQUIRE(c.reports.size() == 7);
  CHECK(c.reports.back().claim == check::Claim::ExternalCheck);
  CHECK(check::refine_and_check(grid666(), z, RefinementOptions{}, {}, false).reports.size() == 6);
  for (const auto& r : c.reports) {
    CAPTURE(check::claim_name(r.claim));
    CHECK(r.ok);
  }
  CHECK(c.first_failure() == nullptr);
}

// proofs/jacobian.md, INTERPRETATIONS I16: the counterexample to C5 on a
// graded grid that the first placement (a rho search along the structured
// step) failed; the quality search of node_placement.hpp step 3 keeps it
// valid, and C5 is claimed on every grid again.
TEST_CASE("C5 holds on the graded grid that was the counterexample to the first placement") {
  pillow_test::RegionCase<3> rc;
  rc.extents = {3, 4, 4};
  rc.selected.assign(48, 0);
  for (const Index<3>& c : {Index<3>{1, 3, 0}, Index<3>{2, 0, 0}, Index<3>{0, 2, 2}, Index<3>{0, 0, 3}})
    rc.selected[static_cast<std::size_t>(rc.cell_id(c))] = 1;
  rc.warp = pillow_test::Warp::Graded;
  rc.spacing = {{1.91, 0.815, 0.77}, {1.445, 1.025, 0.695, 1.805}, {0.575, 0.77, 0.575, 1.055}};
  const auto grid = rc.grid();
  RefinementOptions opt;
  opt.alternative = Alternative::B;
  opt.pair_offset = 1;
  const auto c = check::refine_and_check(grid, rc.zone(), opt);
  for (const auto& r : c.reports)
    if (r.claim != check::Claim::PositiveJacobians) CHECK(r.ok);  // every other claim holds
  CHECK(c.reports[4].ok);
}

// Issue 14 regressions, found by the property tests once C1 saw geometry.
// One cell at the corner of a spherical shell sector, Alternative A, pairs
// from offset 1: a pass-1 duplicate's structured step in pass 2 was 4e-5
// (the extent of a tilted face measured through the element's centroid).
TEST_CASE("C1 and pillowref check hold on one corner cell of a spherical shell sector") {
  pillow_test::RegionCase<3> rc;
  rc.extents = {6, 6, 5};
  rc.selected.assign(static_cast<std::size_t>(rc.cell_count()), 0);
  rc.selected[static_cast<std::size_t>(rc.cell_id({5, 5, 3}))] = 1;
  rc.warp = pillow_test::Warp::SphericalShell;
  RefinementOptions opt;
  opt.alternative = Alternative::A;
  opt.pair_offset = 1;
  const auto c = check::refine_and_check(rc.grid(), rc.zone(), opt);
  for (const auto& r : c.reports) {
    CAPTURE(check::claim_name(r.claim));
    CAPTURE(r.first);
    CHECK(r.ok);
  }
}
