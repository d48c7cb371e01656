#pragma once
/// @file uniform_refinement_zone.inl
/// Bodies of uniform_refinement_zone.hpp (instantiated in kernel2.cpp, kernel3.cpp).

#include "uniform_refinement_zone.hpp"

namespace pillow {

template <int D>
UniformRefinementZone<D>::UniformRefinementZone(const Index<D>& extents) : extents_(extents) {
  std::int64_t n = 1;
  for (int d = 0; d < D; ++d) n *= extents[d];
  selected_.assign(static_cast<std::size_t>(n), 0);
}

template <int D>
void UniformRefinementZone<D>::set_box(const Index<D>& lo, const Index<D>& hi, bool on) {
  for_each_index(lo, hi, [&](const Index<D>& c) { set(c, on); });
}

template <int D>
std::int64_t UniformRefinementZone<D>::size() const {
  std::int64_t n = 0;
  for (char s : selected_) n += s;
  return n;
}

template <int D>
std::vector<std::int64_t> UniformRefinementZone<D>::cells() const {
  std::vector<std::int64_t> out;
  for (std::size_t k = 0; k < selected_.size(); ++k)
    if (selected_[k]) out.push_back(static_cast<std::int64_t>(k));
  return out;
}

}  // namespace pillow
