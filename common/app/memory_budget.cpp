/// @file memory_budget.cpp
/// memory_budget.hpp on Linux: /proc/meminfo, getrlimit, cgroup v2.

#include "memory_budget.hpp"

#include "../io/parse_number.hpp"
#include "../io/printable.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace pillow::app {

namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kb * 1024;
  }
  return kUnlimited;
}

std::uint64_t rlimit_bytes(int resource) {
  struct rlimit r {};
  if (::getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return kUnlimited;
  return static_cast<std::uint64_t>(r.rlim_cur);
}

/// The cgroup v2 limit left: memory.max - memory.current of this process's group.
std::uint64_t cgroup_left() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty()) return kUnlimited;
  std::ifstream max("/sys/fs/cgroup" + path + "/memory.max"), current("/sys/fs/cgroup" + path + "/memory.current");
  std::string m;
  std::uint64_t c = 0;
  if (!(max >> m) || m == "max" || !(current >> c)) return kUnlimited;
  const std::uint64_t limit = std::stoull(m);
  return limit > c ? limit - c : 0;
}

}  // namespace

std::uint64_t available_memory() {
  std::uint64_t v = mem_available();
  v = std::min(v, rlimit_bytes(RLIMIT_AS));
  v = std::min(v, rlimit_bytes(RLIMIT_DATA));
  try {
    v = std::min(v, cgroup_left());
  } catch (const std::exception&) {
    // an unreadable cgroup file limits nothing
  }
  return v;
}

std::uint64_t parse_memory_size(const std::string& text, const std::string& option) {
  auto bad = [&] {
    return std::invalid_argument(option + " " + io::printable(text, 80) +
                                 ": expected a size such as 4G, 512M or 2000000 (bytes)");
  };
  std::size_t used = 0;
  const auto number = io::parse_double_prefix(text, used);
  if (!number) throw bad();
  const double v = *number;
  std::string unit = text.substr(used);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();  // "GB", "GIB"
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
  double scale = 1;
  if (unit == "K")
    scale = 1024.0;
  else if (unit == "M")
    scale = 1024.0 * 1024;
  else if (unit == "G")
    scale = 1024.0 * 1024 * 1024;
  else if (unit == "T")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!unit.empty() && unit != "B")
    throw bad();
  const double bytes = v * scale;
  if (!(bytes >= 1) || !(bytes < 1.8e19)) throw bad();
  return static_cast<std::uint64_t>(bytes);
}

std::string format_bytes(std::uint64_t b) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(b);
  int u = 0;
  while (v >= 1024 && u < 4) v /= 1024, ++u;
  char buf[32];
  if (u == 0)
    std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(b));
  else
    std::snprintf(buf, sizeof buf, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

std::string MemoryLimit::describe() const {
  if (given) return "--max-memory " + format_bytes(bytes);
  return bytes == kUnlimited ? "no known limit" : "the " + format_bytes(bytes) + " available";
}

MemoryLimit memory_limit(const std::string& max_memory_option) {
  MemoryLimit l;
  if (!max_memory_option.empty()) {
    l.bytes = parse_memory_size(max_memory_option, "--max-memory");
    l.given = true;
  } else {
    l.bytes = available_memory();
  }
  return l;
}

void require_memory(const std::string& what, std::uint64_t estimate, const MemoryLimit& limit) {
  if (estimate <= limit.bytes) return;
  throw std::runtime_error(
      what + " needs about " + format_bytes(estimate) + ", more than " + limit.describe() +
      (limit.given ? "; raise --max-memory or do less at once"
                   : "; free memory, do less at once, or set --max-memory if the estimate is too cautious"));
}

}  // namespace pillow::app
