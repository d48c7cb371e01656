// support/region_case.hpp: the failure pictures of the property tests.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("region pictures: a 2D region as rows, y upward - a 3D region as z-slices") {
  pillow_test::RegionCase<2> r2;
  r2.extents = {3, 2};
  r2.selected = {1, 0, 0, 0, 0, 1};  // cells (0,0) and (2,1)
  CHECK(pillow_test::picture(r2) == "grid 3x2, uniform nodes, 2 cells selected\n..#\n#..\n");
  pillow_test::RegionCase<3> r3;
  r3.extents = {2, 1, 2};
  r3.selected = {1, 0, 0, 1};  // (0,0,0) and (1,0,1)
  CHECK(pillow_test::picture(r3) == "grid 2x1x2, uniform nodes, 2 cells selected\nz=0  z=1  \n#.   .#   \n");
}
