// check/element_counts.hpp: claim C4 fails on a broken count, naming the cell.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"

using namespace pillow;
namespace {
const StructuredGrid<3>& grid666() {
  static const StructuredGrid<3> grid({6, 6, 6});
  return grid;
}
UniformRefinementZone<3> zone666() {
  UniformRefinementZone<3> z(grid666().extents());
  z.set_box({2, 2, 2}, {4, 4, 4}, true);
  return z;
}
bool mentions(const check::Report& r, const std::string& what) { return r.first.find(what) != std::string::npos; }
}  // namespace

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
