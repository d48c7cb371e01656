// check/element_counts.hpp: claim C4 fails on a broken count, naming the cell.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("C4 fails when a selected cell loses an element, naming the cell") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  UniformRefinementZone<3> wider = z;
  wider.set({1, 2, 2}, true);  // a cell that was not refined now claims to be in Ω_URZ
  const auto rep = check::element_counts(r, wider);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "cell (1,2,2) is in the uniform refinement zone"));
  r.pairs.front().surface_faces += 1;  // the pillow arithmetic no longer adds up
  CHECK(mentions(check::element_counts(r, z), "plus |F| of every pillow"));
}
