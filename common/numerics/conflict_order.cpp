/// @file conflict_order.cpp
/// Body of run_in_conflict_order() and resolve_threads() (conflict_order.hpp).

#include "conflict_order.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <string>
#include <thread>

namespace pillow {

void run_in_conflict_order(const ConflictGraph& g, int threads, const std::function<void(std::int32_t)>& task) {
  const std::int32_t n = g.size();
  if (threads <= 1 || n < 2) {
    for (std::int32_t i = 0; i < n; ++i) task(i);
    return;
  }
  // waiting[i]: earlier conflicting tasks not finished yet. The task whose
  // decrement reaches 0 queues i; the decrements form one release sequence,
  // so every earlier conflicting task's writes happen before i starts.
  const auto waiting = std::make_unique<std::atomic<std::int32_t>[]>(static_cast<std::size_t>(n));
  std::priority_queue<std::int32_t, std::vector<std::int32_t>, std::greater<>> ready;
  for (std::int32_t i = 0; i < n; ++i) {
    waiting[static_cast<std::size_t>(i)].store(g.earlier(i), std::memory_order_relaxed);
    if (g.earlier(i) == 0) ready.push(i);
  }
  std::mutex m;  // guards ready, finished, stop, error
  std::condition_variable wake;
  std::int32_t finished = 0;
  bool stop = false;
  std::exception_ptr error;

  // A worker takes a batch of the lowest ready tasks (they cannot conflict with one another: of two that do, the
  // later waits for the earlier), runs them, and queues what they released when it takes the next batch: one lock
  // per batch, not two per task. A batch is at most kBatch tasks and a 1/threads share of the ready ones, so that
  // the other workers are not left idle.
  constexpr std::size_t kBatch = 16;
  auto work = [&] {
    std::vector<std::int32_t> batch, released;
    std::unique_lock lock(m);
    for (;;) {
      for (std::int32_t j : released) ready.push(j);
      if (released.size() > 1)
        wake.notify_all();
      else if (!released.empty())
        wake.notify_one();
      released.clear();
      finished += static_cast<std::int32_t>(batch.size());
      batch.clear();
      if (finished == n) wake.notify_all();
      wake.wait(lock, [&] { return stop || !ready.empty() || finished == n; });
      if (stop || ready.empty()) return;
      const std::size_t take =
          std::clamp<std::size_t>(ready.size() / static_cast<std::size_t>(threads), std::size_t{1}, kBatch);
      while (batch.size() < take) {
        batch.push_back(ready.top());
        ready.pop();
      }
      lock.unlock();
      try {
        for (std::int32_t i : batch) {
          task(i);
          for (std::int32_t j : g.later(i))
            if (waiting[static_cast<std::size_t>(j)].fetch_sub(1, std::memory_order_acq_rel) == 1)
              released.push_back(j);
        }
      } catch (...) {
        lock.lock();
        if (!error) error = std::current_exception();
        stop = true;
        wake.notify_all();
        return;
      }
      lock.lock();
    }
  };
  std::vector<std::thread> helpers;
  std::exception_ptr start_error;
  try {
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
  } catch (...) {
    start_error = std::current_exception();  // fewer threads: the ones started (and this one) do the work
  }
  work();
  for (std::thread& t : helpers) t.join();
  if (error) std::rethrow_exception(error);
  if (finished != n && start_error) std::rethrow_exception(start_error);
}

int resolve_threads(int requested) {
  if (requested < 0 || requested > kMaxThreads)
    throw std::invalid_argument("--threads " + std::to_string(requested) + ": expected 0 (every core) to " +
                                std::to_string(kMaxThreads));
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace pillow
