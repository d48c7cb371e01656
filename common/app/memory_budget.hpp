#pragma once
/// @file memory_budget.hpp
/// Memory a user can see (issue 12): the memory a run may use
/// (`--max-memory`, by default what the machine has available), a refusal
/// before the work starts when the estimate is over it, and allocation
/// failures reported with the phase they happened in.

#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>

namespace pillow::app {

/// The memory this process may still use, in bytes: the smallest of the
/// system's MemAvailable (/proc/meminfo), the soft RLIMIT_AS and
/// RLIMIT_DATA (`ulimit -v`, `ulimit -d`) and a cgroup v2 memory.max.
std::uint64_t available_memory();

/// "4G", "512M", "1.5GiB", "2000000" (bytes), "64k": binary multiples.
/// @throws std::invalid_argument naming `option` when it is not a size.
std::uint64_t parse_memory_size(const std::string& text, const std::string& option);

/// "3.9 GiB", "512 MiB", "12 KiB", "100 bytes".
std::string format_bytes(std::uint64_t bytes);

/// The limit a run works under: `--max-memory` when given, else available_memory().
struct MemoryLimit {
  std::uint64_t bytes = 0;
  bool given = false;            ///< from --max-memory
  std::string describe() const;  ///< "the 3.9 GiB available" or "--max-memory 2 GiB"
};
MemoryLimit memory_limit(const std::string& max_memory_option);

/// Refuse a run whose estimate exceeds the limit.
/// @param what      the work, e.g. "refine of 8 000 000 cells (8 selected)"
/// @param estimate  its peak memory estimate, bytes
/// @throws std::runtime_error with one line naming the estimate and --max-memory
void require_memory(const std::string& what, std::uint64_t estimate, const MemoryLimit& limit);

/// Run f(); an allocation failure inside becomes one line naming the phase.
template <class F>
decltype(auto) in_phase(const std::string& phase, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory while " + phase + " (see --max-memory and README \"Memory\")");
  }
}

}  // namespace pillow::app
