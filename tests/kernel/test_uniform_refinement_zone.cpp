// kernel/uniform_refinement_zone.hpp: Ω_URZ as boxes selected and taken away.
#include <doctest/doctest.h>

#include "common/kernel/uniform_refinement_zone.hpp"

using namespace pillow;

TEST_CASE("uniform refinement zone: boxes in and out, cells in id order") {
  UniformRefinementZone<2> z({4, 3});
  CHECK(z.empty());
  z.set_box({1, 0}, {3, 2}, true);  // 2 x 2
  CHECK(z.size() == 4);
  z.set({1, 1}, false);
  CHECK(z.size() == 3);
  CHECK(z.cells() == std::vector<std::int64_t>{1, 2, 6});
  CHECK(z.contains(Index<2>{2, 1}));
  CHECK(z.contains(std::int64_t{6}));
  CHECK_FALSE(z.contains(Index<2>{1, 1}));
  CHECK(z.index(6) == Index<2>{2, 1});
  UniformRefinementZone<2> same({4, 3});
  for (std::int64_t c : {1, 2, 6}) same.set(c, true);
  CHECK(same == z);
}
