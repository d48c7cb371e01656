/// @file union_find.cpp
/// UnionFind (union_find.hpp).

#include "union_find.hpp"

#include <numeric>
#include <utility>

namespace pillow {

UnionFind::UnionFind(std::size_t n) : parent_(n), sets_(n) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
}

std::size_t UnionFind::find(std::size_t i) {
  while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
  return i;
}

bool UnionFind::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (b < a) std::swap(a, b);
  parent_[b] = a;  // the smaller root represents the set
  --sets_;
  return true;
}

}  // namespace pillow
