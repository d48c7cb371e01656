#pragma once
/// @file uniform_refinement_zone.hpp
/// Ω_URZ, the uniform refinement zone: the original cells selected for
/// two-refinement (thesis §1.3.1; SPEC §1). Every cell of it must end as
/// exactly 2^D elements.

#include <cstdint>
#include <vector>

#include "../numerics/index_box.hpp"
#include "../numerics/point.hpp"

namespace pillow {

template <int D>
class UniformRefinementZone {
 public:
  /// Nothing selected in a grid of `extents` cells.
  explicit UniformRefinementZone(const Index<D>& extents);

  const Index<D>& extents() const { return extents_; }
  std::int64_t cell_count() const { return static_cast<std::int64_t>(selected_.size()); }

  bool contains(std::int64_t cell) const { return selected_[static_cast<std::size_t>(cell)] != 0; }
  bool contains(const Index<D>& c) const { return contains(id(c)); }
  void set(const Index<D>& c, bool on) { selected_[static_cast<std::size_t>(id(c))] = on ? 1 : 0; }
  void set(std::int64_t cell, bool on) { selected_[static_cast<std::size_t>(cell)] = on ? 1 : 0; }

  /// Select (or unselect) the half-open box lo <= c < hi.
  /// @pre 0 <= lo_d < hi_d <= N_d (the caller validates user input).
  void set_box(const Index<D>& lo, const Index<D>& hi, bool on);

  /// Number of selected cells.
  std::int64_t size() const;
  bool empty() const { return size() == 0; }

  /// Selected cells in increasing id order.
  std::vector<std::int64_t> cells() const;

  std::int64_t id(const Index<D>& c) const { return linear_index(extents_, c); }
  Index<D> index(std::int64_t v) const { return multi_index(extents_, v); }

  bool operator==(const UniformRefinementZone&) const = default;

 private:
  Index<D> extents_;
  std::vector<char> selected_;
};

extern template class UniformRefinementZone<2>;
extern template class UniformRefinementZone<3>;

}  // namespace pillow
