#pragma once
/// @file union_find.hpp
/// Disjoint sets over 0..n-1 with path halving, where every set is
/// represented by its smallest member: the one union-find of the project
/// (the manifold test's fans of F around a node, the pairing rule's
/// independent rebuild of them, and the merging of coincident nodes in the
/// external checks).

#include <cstddef>
#include <vector>

namespace pillow {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n);
  /// The smallest member of i's set.
  std::size_t find(std::size_t i);
  /// Join the sets of a and b; @return true when they were apart.
  bool unite(std::size_t a, std::size_t b);
  /// Number of sets.
  std::size_t sets() const { return sets_; }

 private:
  std::vector<std::size_t> parent_;
  std::size_t sets_ = 0;
};

}  // namespace pillow
