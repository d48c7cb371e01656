#pragma once
/// @file settled_nodes.hpp
/// The nodes `optimize` (optimize.hpp) left alone as good enough
/// (kOptimizeEnough: every corner of their elements at least that) and whose
/// elements no move has changed since: the same positions give the same
/// corners, so such a node would be left alone again, and a sweep skips it
/// without a look. Work only where quality can improve, with the output of
/// a sweep that looks at every node.

#include <atomic>
#include <cstddef>
#include <memory>

#include "smoothing_problem.hpp"

namespace pillow {

template <int D>
class SettledNodes {
 public:
  /// None settled.
  explicit SettledNodes(const SmoothingProblem<D>& p)
      : p_(&p), settled_(std::make_unique<std::atomic<char>[]>(static_cast<std::size_t>(p.node_count()))) {}

  bool settled(NodeId n) const { return flag(n).load(std::memory_order_relaxed) != 0; }
  /// Node n was left alone as good enough.
  void settle(NodeId n) { flag(n).store(1, std::memory_order_relaxed); }
  /// Node n moved: every node of its elements (n among them) may be judged otherwise now.
  /// Two nodes that share no element may clear a common neighbour's flag at once (optimize's threads): the flags are
  /// atomic, and the conflict order (conflict_order.hpp) orders every write with the reads of the flag's node.
  void moved(NodeId n) {
    for (ElementId e : p_->elements_of(n))
      for (NodeId m : p_->mesh->element(e)) flag(m).store(0, std::memory_order_relaxed);
  }

 private:
  std::atomic<char>& flag(NodeId n) const { return settled_[static_cast<std::size_t>(n)]; }
  const SmoothingProblem<D>* p_;
  std::unique_ptr<std::atomic<char>[]> settled_;
};

}  // namespace pillow
