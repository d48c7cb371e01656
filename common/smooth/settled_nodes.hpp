#pragma once
/// @file settled_nodes.hpp
/// The nodes `optimize` (optimize.hpp) left alone as good enough
/// (kOptimizeEnough: every corner of their elements at least that) and whose
/// elements no move has changed since: the same positions give the same
/// corners, so such a node would be left alone again, and a sweep skips it
/// without a look. Work only where quality can improve, with the output of
/// a sweep that looks at every node.

#include <cstddef>
#include <vector>

#include "smoothing_problem.hpp"

namespace pillow {

template <int D>
class SettledNodes {
 public:
  /// None settled.
  explicit SettledNodes(const SmoothingProblem<D>& p) : p_(&p), settled_(static_cast<std::size_t>(p.node_count()), 0) {}

  bool settled(NodeId n) const { return settled_[static_cast<std::size_t>(n)] != 0; }
  /// Node n was left alone as good enough.
  void settle(NodeId n) { settled_[static_cast<std::size_t>(n)] = 1; }
  /// Node n moved: every node of its elements (n among them) may be judged otherwise now.
  void moved(NodeId n) {
    for (ElementId e : p_->elements_of(n))
      for (NodeId m : p_->mesh->element(e)) settled_[static_cast<std::size_t>(m)] = 0;
  }

 private:
  const SmoothingProblem<D>* p_;
  std::vector<char> settled_;
};

}  // namespace pillow
