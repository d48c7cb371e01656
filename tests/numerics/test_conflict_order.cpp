// numerics/conflict_order.hpp: the conflict graph of a loop's tasks, and the
// schedule that runs every conflicting pair in index order on any number of
// threads (what makes optimize's output independent of --threads).
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/numerics/conflict_order.hpp"

using namespace pillow;

namespace {
/// A random symmetric relation on n tasks, each task's partners within `reach` of it (as nodes sharing an element
/// are near one another in a mesh's numbering), as adjacency lists.
std::vector<std::vector<std::int32_t>> random_relation(std::int32_t n, int reach, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<std::int32_t>> adj(static_cast<std::size_t>(n));
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < std::min(n, i + reach); ++j)
      if (rng() % 3 == 0) {
        adj[static_cast<std::size_t>(i)].push_back(j);
        adj[static_cast<std::size_t>(j)].push_back(i);
      }
  return adj;
}

ConflictGraph graph_of(const std::vector<std::vector<std::int32_t>>& adj) {
  return ConflictGraph(static_cast<std::int32_t>(adj.size()),
                       [&](std::int32_t i, std::vector<std::int32_t>& out) { out = adj[static_cast<std::size_t>(i)]; });
}

/// A Gauss-Seidel sweep: each task replaces its value by a non-linear mix of its neighbours' current values, so that
/// a different order of any two neighbours changes the bits.
std::vector<double> sweep(const std::vector<std::vector<std::int32_t>>& adj, const ConflictGraph& g, int threads) {
  std::vector<double> x(adj.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1.0 + 0.001 * static_cast<double>(i);
  for (int s = 0; s < 3; ++s)
    run_in_conflict_order(g, threads, [&](std::int32_t i) {
      double v = x[static_cast<std::size_t>(i)];
      for (std::int32_t j : adj[static_cast<std::size_t>(i)]) v = std::sin(v + 0.7 * x[static_cast<std::size_t>(j)]);
      x[static_cast<std::size_t>(i)] = v;
    });
  return x;
}
}  // namespace

TEST_CASE("conflict graph: each pair once, from its earlier task's list") {
  // The symmetric relation {0-2, 1-2, 1-3}, with repeats, a self-entry and out-of-range entries to ignore.
  const std::vector<std::vector<std::int32_t>> lists{{2, 2, 0, 7}, {3, 2}, {1, -1, 0}, {1}};
  const ConflictGraph g = graph_of(lists);
  REQUIRE(g.size() == 4);
  CHECK(g.pairs() == 3);
  auto later = [&](std::int32_t i) { return std::vector<std::int32_t>(g.later(i).begin(), g.later(i).end()); };
  CHECK(later(0) == std::vector<std::int32_t>{2});
  CHECK(later(1) == std::vector<std::int32_t>{2, 3});
  CHECK(g.later(2).empty());
  CHECK(g.later(3).empty());
  CHECK(g.earlier(0) == 0);
  CHECK(g.earlier(1) == 0);
  CHECK(g.earlier(2) == 2);
  CHECK(g.earlier(3) == 1);
}

TEST_CASE("conflict order: a Gauss-Seidel sweep gives the plain loop's bits on 1 to 4 threads") {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const auto adj = random_relation(3000, 40, seed);
    const ConflictGraph g = graph_of(adj);
    const std::vector<double> loop = sweep(adj, g, 1);
    for (int threads : {2, 3, 4}) {
      CAPTURE(seed);
      CAPTURE(threads);
      CHECK(sweep(adj, g, threads) == loop);
    }
  }
}

TEST_CASE("conflict order: every conflicting pair runs in index order, and every task once") {
  const auto adj = random_relation(4000, 30, 11);
  const ConflictGraph g = graph_of(adj);
  std::atomic<std::int64_t> clock = 0;
  std::vector<std::int64_t> start(adj.size(), -1), end(adj.size(), -1);
  std::vector<int> runs(adj.size(), 0);
  run_in_conflict_order(g, 3, [&](std::int32_t i) {
    start[static_cast<std::size_t>(i)] = clock++;
    ++runs[static_cast<std::size_t>(i)];
    end[static_cast<std::size_t>(i)] = clock++;
  });
  int out_of_order = 0, not_once = 0;
  for (std::size_t i = 0; i < adj.size(); ++i) {
    not_once += runs[i] != 1;
    for (std::int32_t j : adj[i])
      if (static_cast<std::size_t>(j) > i && !(end[i] < start[static_cast<std::size_t>(j)])) ++out_of_order;
  }
  CHECK(not_once == 0);
  CHECK(out_of_order == 0);
}

TEST_CASE("conflict order: no tasks, one task, more threads than tasks") {
  int ran = 0;
  run_in_conflict_order(ConflictGraph(), 4, [&](std::int32_t) { ++ran; });
  CHECK(ran == 0);
  const auto none = [](std::int32_t, std::vector<std::int32_t>&) {};
  run_in_conflict_order(ConflictGraph(1, none), 4, [&](std::int32_t) { ++ran; });
  CHECK(ran == 1);
  std::atomic<int> count = 0;
  run_in_conflict_order(ConflictGraph(3, none), 8, [&](std::int32_t) { ++count; });
  CHECK(count == 3);
}

TEST_CASE("conflict order: a task's exception reaches the caller, after the running tasks finish") {
  const auto adj = random_relation(2000, 20, 5);
  const ConflictGraph g = graph_of(adj);
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran = 0;
    CHECK_THROWS_WITH_AS(run_in_conflict_order(g, threads,
                                               [&](std::int32_t i) {
                                                 ++ran;
                                                 if (i == 700) throw std::runtime_error("task 700 failed");
                                               }),
                         "task 700 failed", std::runtime_error);
    CHECK(ran < 2000);  // the tasks not started when it threw were skipped
  }
}

TEST_CASE("resolve_threads: 0 is every core, a count is itself, the rest a clear error") {
  CHECK(resolve_threads(0) >= 1);
  CHECK(resolve_threads(3) == 3);
  CHECK_THROWS_WITH_AS(resolve_threads(-1), "--threads -1: expected 0 (every core) to 1024", std::invalid_argument);
  CHECK_THROWS_AS(resolve_threads(kMaxThreads + 1), std::invalid_argument);
  CHECK(resolve_threads(kMaxThreads) == kMaxThreads);
}
