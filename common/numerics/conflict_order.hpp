#pragma once
/// @file conflict_order.hpp
/// A loop's tasks on several threads with the loop's result. A sequential
/// loop runs tasks 0, 1, ..., n-1 in turn; two tasks conflict when one of
/// them writes what the other reads or writes. Any schedule that runs every
/// conflicting pair in index order gives each task the same inputs as the
/// loop does (conflict serialisability), so what the tasks compute does not
/// depend on the number of threads, and tasks that do not conflict may run
/// at once. `optimize` (smooth/optimize.hpp) runs its Gauss-Seidel sweeps
/// this way: a node conflicts with the nodes it shares an element with.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace pillow {

/// For each task, the later tasks it conflicts with, and how many earlier
/// ones it waits for.
class ConflictGraph {
 public:
  /// No tasks.
  ConflictGraph() = default;

  /// @param n           number of tasks
  /// @param neighbours  neighbours(i, out) appends to `out` the tasks that
  ///                    conflict with task i, in any order; repeats, i itself
  ///                    and tasks outside 0..n-1 are ignored.
  /// @pre  the lists are symmetric (j in i's list exactly when i is in j's):
  ///       a pair is taken from its earlier task's list.
  template <class Neighbours>
  ConflictGraph(std::int32_t n, Neighbours&& neighbours);

  std::int32_t size() const { return static_cast<std::int32_t>(earlier_.size()); }
  /// How many tasks before i conflict with it.
  std::int32_t earlier(std::int32_t i) const { return earlier_[static_cast<std::size_t>(i)]; }
  /// The tasks after i that conflict with it, increasing.
  std::span<const std::int32_t> later(std::int32_t i) const {
    const auto k = static_cast<std::size_t>(i);
    return {later_.data() + offsets_[k], later_.data() + offsets_[k + 1]};
  }
  /// Number of conflicting pairs.
  std::int64_t pairs() const { return static_cast<std::int64_t>(later_.size()); }

 private:
  std::vector<std::int64_t> offsets_{0};
  std::vector<std::int32_t> later_;
  std::vector<std::int32_t> earlier_;
};

/// Run task(i) for every task of `g`, on up to `threads` threads (the calling
/// thread among them), each task only after every earlier task it conflicts
/// with has finished. Ready tasks start lowest index first.
/// @param threads  1 (or less): the plain loop, in index order.
/// @pre  task(i) and task(j) touch common data only where g says they conflict.
/// @post every task ran once, unless one threw: then the tasks that had not
///       started are skipped, and the first exception caught is rethrown once
///       the running tasks have finished.
void run_in_conflict_order(const ConflictGraph& g, int threads, const std::function<void(std::int32_t)>& task);

/// The number of threads a `--threads N` request means: N, or for 0 every
/// core the machine reports (at least 1).
/// @throws std::invalid_argument below 0 or above kMaxThreads.
int resolve_threads(int requested);

/// More threads than this is a mistake, not a request (a clear error).
inline constexpr int kMaxThreads = 1024;

template <class Neighbours>
ConflictGraph::ConflictGraph(std::int32_t n, Neighbours&& neighbours) : earlier_(static_cast<std::size_t>(n), 0) {
  offsets_.reserve(static_cast<std::size_t>(n) + 1);
  std::vector<std::int32_t> mine;
  for (std::int32_t i = 0; i < n; ++i) {
    mine.clear();
    neighbours(i, mine);
    std::erase_if(mine, [&](std::int32_t j) { return j <= i || j >= n; });
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    for (std::int32_t j : mine) ++earlier_[static_cast<std::size_t>(j)];
    later_.insert(later_.end(), mine.begin(), mine.end());
    offsets_.push_back(static_cast<std::int64_t>(later_.size()));
  }
}

}  // namespace pillow
