// numerics/union_find.hpp: sets join, count and are represented by their
// smallest member (what the coincident-node merge relies on).
#include <doctest/doctest.h>

#include "common/numerics/union_find.hpp"

using namespace pillow;

TEST_CASE("union-find: joins, counts, and the smallest member represents a set") {
  UnionFind u(6);
  CHECK(u.sets() == 6);
  CHECK(u.unite(4, 2));
  CHECK(u.unite(5, 4));
  CHECK_FALSE(u.unite(2, 5));  // already together
  CHECK(u.sets() == 4);
  CHECK(u.find(5) == 2);
  CHECK(u.find(4) == 2);
  CHECK(u.unite(3, 0));
  CHECK(u.unite(2, 3));
  CHECK(u.find(5) == 0);
  CHECK(u.find(1) == 1);
  CHECK(u.sets() == 2);
}
