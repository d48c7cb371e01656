#pragma once
/// @file index_box.hpp
/// Integer boxes of D-space: the lexicographic code of an index (axis 0
/// fastest) and its inverse, and the walk over every index of a half-open
/// box. The one place the project turns a cell or node index into a number
/// and back, and walks a box of them.

#include <array>
#include <cstddef>
#include <cstdint>

namespace pillow {

/// sum_d i_d prod_{e<d} n_e: the position of index i in a box of extents n, axis 0 fastest.
template <class T, std::size_t D>
std::int64_t linear_index(const std::array<T, D>& n, const std::array<T, D>& i) {
  std::int64_t id = 0;
  for (int d = static_cast<int>(D) - 1; d >= 0; --d)
    id = id * n[static_cast<std::size_t>(d)] + i[static_cast<std::size_t>(d)];
  return id;
}

/// The index at position `id` of a box of extents n (inverse of linear_index).
template <class T, std::size_t D>
std::array<T, D> multi_index(const std::array<T, D>& n, std::int64_t id) {
  std::array<T, D> i{};
  for (std::size_t d = 0; d < D; ++d) {
    i[d] = static_cast<T>(id % n[d]);
    id /= n[d];
  }
  return i;
}

/// Call f(i) for every index lo <= i < hi (component-wise), axis 0 fastest.
/// @pre lo_d < hi_d for every d.
template <class T, std::size_t D, class F>
void for_each_index(const std::array<T, D>& lo, const std::array<T, D>& hi, F&& f) {
  std::array<T, D> i = lo;
  while (true) {
    f(i);
    std::size_t d = 0;
    for (; d < D; ++d) {
      if (++i[d] < hi[d]) break;
      i[d] = lo[d];
    }
    if (d == D) return;
  }
}

}  // namespace pillow
