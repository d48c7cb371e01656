#include <doctest/doctest.h>

#include "common/kernel/slice_pair.hpp"

using namespace pillow;

TEST_CASE("slice pairs from the origin - an odd last layer is a pair of one") {
  const auto p = slice_pairs(0, 5, 0);
  REQUIRE(p.size() == 3);
  CHECK(p[0].first_layer == 0);
  CHECK(p[0].layers == 2);
  CHECK(p[1].first_layer == 2);
  CHECK(p[2].first_layer == 4);
  CHECK(p[2].layers == 1);
}

TEST_CASE("pair offset 1 leaves the first layer alone") {
  const auto p = slice_pairs(1, 5, 1);
  REQUIRE(p.size() == 3);
  CHECK(p[0].layers == 1);
  CHECK(p[1].first_layer == 1);
  CHECK(p[1].layers == 2);
  CHECK(p[2].first_layer == 3);
  CHECK(p[2].layers == 2);
  CHECK(slice_pair_of_layer(1, 5, 1, 4).first_layer == 3);
}

TEST_CASE("a one-layer axis is one pair of one") {
  const auto p = slice_pairs(2, 1, 0);
  REQUIRE(p.size() == 1);
  CHECK(p[0].layers == 1);
  CHECK(p[0].contains_layer(0));
  CHECK_FALSE(p[0].contains_layer(1));
}

TEST_CASE("slice pairs of width 1 (three-refinement): every layer is a full pair of its own") {
  const auto p = slice_pairs(1, 4, 0, 1);
  REQUIRE(p.size() == 4);
  for (int l = 0; l < 4; ++l) {
    CHECK(p[static_cast<std::size_t>(l)].first_layer == l);
    CHECK(p[static_cast<std::size_t>(l)].layers == 1);
    CHECK(p[static_cast<std::size_t>(l)].full());
    CHECK(slice_pair_of_layer(1, 4, 0, l, 1) == p[static_cast<std::size_t>(l)]);
  }
  CHECK_FALSE(slice_pairs(0, 5, 0)[2].full());  // two-refinement's odd last layer
  CHECK(slice_pairs(0, 5, 0)[0].full());
}
