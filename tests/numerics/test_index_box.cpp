// numerics/index_box.hpp: the lexicographic code (axis 0 fastest) and its
// inverse, and the walk over a half-open box, checked against an explicit
// enumeration.
#include <doctest/doctest.h>

#include <array>
#include <vector>

#include "common/numerics/index_box.hpp"

using namespace pillow;

TEST_CASE("index box: linear_index and multi_index are inverse, axis 0 fastest") {
  const std::array<int, 3> n{3, 4, 5};
  std::int64_t id = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++id) {
        const std::array<int, 3> c{i, j, k};
        CHECK(linear_index(n, c) == id);
        CHECK(multi_index(n, id) == c);
      }
  CHECK(id == 60);
}

TEST_CASE("index box: for_each_index visits every index of the box once, in code order") {
  const std::array<int, 2> lo{1, 2}, hi{4, 5};
  std::vector<std::array<int, 2>> seen;
  for_each_index(lo, hi, [&](const std::array<int, 2>& i) { seen.push_back(i); });
  REQUIRE(seen.size() == 9);
  CHECK(seen.front() == std::array<int, 2>{1, 2});
  CHECK(seen[1] == std::array<int, 2>{2, 2});  // axis 0 first
  CHECK(seen[3] == std::array<int, 2>{1, 3});
  CHECK(seen.back() == std::array<int, 2>{3, 4});
  // 64-bit indices (bucket keys) and a box of one.
  int count = 0;
  for_each_index(std::array<std::int64_t, 3>{-5, 7, 0}, std::array<std::int64_t, 3>{-4, 8, 1},
                 [&](const std::array<std::int64_t, 3>& i) {
                   CHECK(i == std::array<std::int64_t, 3>{-5, 7, 0});
                   ++count;
                 });
  CHECK(count == 1);
}
