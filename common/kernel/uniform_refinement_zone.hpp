#pragma once
/// @file uniform_refinement_zone.hpp
/// Ω_URZ, the uniform refinement zone: the original cells selected for
/// two-refinement (thesis §1.3.1; SPEC §1). Every cell of it must end as
/// exactly 2^D elements.

#include <cstdint>
#include <string>
#include <vector>

#include "structured_grid.hpp"

namespace pillow {

template <int D>
class UniformRefinementZone {
 public:
  explicit UniformRefinementZone(const Index<D>& extents) : extents_(extents) {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) n *= extents[d];
    selected_.assign(static_cast<std::size_t>(n), 0);
  }

  const Index<D>& extents() const { return extents_; }
  std::int64_t cell_count() const { return static_cast<std::int64_t>(selected_.size()); }

  bool contains(std::int64_t cell) const { return selected_[static_cast<std::size_t>(cell)] != 0; }
  bool contains(const Index<D>& c) const { return contains(id(c)); }
  void set(const Index<D>& c, bool on) { selected_[static_cast<std::size_t>(id(c))] = on ? 1 : 0; }
  void set(std::int64_t cell, bool on) { selected_[static_cast<std::size_t>(cell)] = on ? 1 : 0; }

  /// Select (or unselect) the half-open box lo <= c < hi, clipped to nothing:
  /// @pre 0 <= lo_d < hi_d <= N_d (the caller validates user input).
  void set_box(const Index<D>& lo, const Index<D>& hi, bool on) {
    Index<D> c = lo;
    while (true) {
      set(c, on);
      int d = 0;
      for (; d < D; ++d) {
        if (++c[d] < hi[d]) break;
        c[d] = lo[d];
      }
      if (d == D) break;
    }
  }

  std::int64_t size() const {
    std::int64_t n = 0;
    for (char s : selected_) n += s;
    return n;
  }
  bool empty() const { return size() == 0; }

  /// Selected cells in increasing id order.
  std::vector<std::int64_t> cells() const {
    std::vector<std::int64_t> out;
    for (std::size_t k = 0; k < selected_.size(); ++k)
      if (selected_[k]) out.push_back(static_cast<std::int64_t>(k));
    return out;
  }

  std::int64_t id(const Index<D>& c) const {
    std::int64_t v = 0;
    for (int d = D - 1; d >= 0; --d) v = v * extents_[d] + c[d];
    return v;
  }
  Index<D> index(std::int64_t v) const {
    Index<D> c{};
    for (int d = 0; d < D; ++d) {
      c[d] = static_cast<int>(v % extents_[d]);
      v /= extents_[d];
    }
    return c;
  }

  bool operator==(const UniformRefinementZone&) const = default;

 private:
  Index<D> extents_;
  std::vector<char> selected_;
};

}  // namespace pillow
