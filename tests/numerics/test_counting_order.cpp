// numerics/counting_order.hpp: the stable counting sort by a small key, and
// the stable sort of one group, against std::stable_sort.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "common/numerics/counting_order.hpp"

using namespace pillow;

TEST_CASE("counting order: the indices by key then index, keys out of range left out") {
  std::mt19937 rng(3);
  for (const std::size_t keys : {1u, 7u, 500u}) {
    std::vector<std::size_t> key(3000);
    for (auto& k : key) k = rng() % (keys + 2);  // keys and keys + 1 are out of range
    CountingOrder c = counting_order(key.size(), keys, [&](std::size_t i) { return key[i]; });
    std::vector<std::size_t> want;
    for (std::size_t i = 0; i < key.size(); ++i)
      if (key[i] < keys) want.push_back(i);
    std::stable_sort(want.begin(), want.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    CHECK(c.order == want);
    REQUIRE(c.groups() == keys);
    std::size_t held = 0;
    for (std::size_t k = 0; k < keys; ++k) {
      for (std::size_t i : c.group(k)) CHECK(key[i] == k);
      held += c.group(k).size();
    }
    CHECK(held == want.size());
    CHECK(held < key.size());  // some were out of range
  }
  CHECK(counting_order(0, 4, [](std::size_t) { return std::size_t{0}; }).order.empty());
}

TEST_CASE("stable sort of a group: std::stable_sort's order, below and above 32 entries") {
  std::mt19937 rng(4);
  for (const int n : {0, 1, 2, 5, 32, 33, 200}) {
    std::vector<std::pair<int, int>> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = {static_cast<int>(rng() % 5), i};  // many ties
    auto want = v;
    auto by_first = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(want.begin(), want.end(), by_first);
    stable_sort_group(v.begin(), v.end(), by_first);
    CHECK(v == want);
  }
}
