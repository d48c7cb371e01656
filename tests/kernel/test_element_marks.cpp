// kernel/element_marks.hpp: membership whose clear costs its size.
#include <doctest/doctest.h>

#include "common/kernel/element_marks.hpp"

using namespace pillow;

TEST_CASE("marks: insert once, sorted members, clear") {
  Marks m;
  CHECK(m.insert(7));
  CHECK(m.insert(2));
  CHECK_FALSE(m.insert(7));
  CHECK(m.contains(2));
  CHECK_FALSE(m.contains(3));
  CHECK_FALSE(m.contains(1000));  // beyond what was ever marked
  CHECK(m.sorted() == std::vector<std::int32_t>{2, 7});
  CHECK(m.size() == 2);
  m.clear();
  CHECK(m.size() == 0);
  CHECK_FALSE(m.contains(7));
  CHECK(m.insert(7));
}
