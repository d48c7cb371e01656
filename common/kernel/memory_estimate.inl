#pragma once
/// @file memory_estimate.inl
/// Bodies of memory_estimate.hpp.

#include "memory_estimate.hpp"

namespace pillow {

template <int D>
std::int64_t halo_cells(const UniformRefinementZone<D>& urz, int radius) {
  const Index<D>& n = urz.extents();
  Index<D> lo, hi;
  lo.fill(1 << 30);
  hi.fill(-1);
  bool any = false;
  for (std::int64_t c : urz.cells()) {
    const Index<D> i = urz.index(c);
    any = true;
    for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], i[d]), hi[d] = std::max(hi[d], i[d]);
  }
  if (!any) return 0;
  Index<D> size{};
  std::int64_t total = 1;
  for (int d = 0; d < D; ++d) {
    lo[d] = std::max(0, lo[d] - radius);
    hi[d] = std::min(n[d] - 1, hi[d] + radius);
    size[d] = hi[d] - lo[d] + 1;
    total *= size[d];
  }
  auto local_id = [&](Index<D> i) {
    for (int d = 0; d < D; ++d) i[d] -= lo[d];
    return linear_index(size, i);
  };
  std::vector<char> mark(static_cast<std::size_t>(total), 0);
  for (std::int64_t c : urz.cells()) mark[static_cast<std::size_t>(local_id(urz.index(c)))] = 1;
  // Dilate axis by axis (a box neighbourhood is the product of segments).
  std::int64_t stride = 1;
  for (int d = 0; d < D; ++d) {
    std::vector<char> next(mark.size(), 0);
    for (std::int64_t k = 0; k < total; ++k) {
      if (!mark[static_cast<std::size_t>(k)]) continue;
      const std::int64_t pos = (k / stride) % size[d];
      for (int r = -radius; r <= radius; ++r)
        if (pos + r >= 0 && pos + r < size[d]) next[static_cast<std::size_t>(k + r * stride)] = 1;
    }
    mark.swap(next);
    stride *= size[d];
  }
  std::int64_t halo = 0;
  for (char m : mark) halo += m;
  return halo - urz.size();
}

template <int D>
std::int64_t element_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz, int refinement) {
  std::int64_t per_cell = 1;
  for (int d = 0; d < D; ++d) per_cell *= refinement;
  return grid.cell_count() + (per_cell - 1) * urz.size() + per_cell * halo_cells(urz, 2);
}

template <int D>
std::uint64_t refinement_memory_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                                         bool smoothing, int refinement) {
  const auto cells = static_cast<std::uint64_t>(grid.cell_count());
  const auto elements = static_cast<std::uint64_t>(element_estimate(grid, urz, refinement));
  return kBaseBytes + kBytesPerGridCell * cells +
         (kBytesPerElement + (smoothing ? kSmoothingBytesPerElement : 0)) * elements;
}

template <int D>
std::uint64_t window_memory_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                                     const CellWindow<D>& window, bool smoothing, int refinement) {
  const auto cells = static_cast<std::uint64_t>(window.cell_count());
  const auto beyond = static_cast<std::uint64_t>(grid.cell_count()) - cells;
  const auto elements = static_cast<std::uint64_t>(element_estimate(grid, urz, refinement)) - beyond;
  return kBaseBytes + kBytesPerGridCell * cells +
         (kBytesPerElement + (smoothing ? kSmoothingBytesPerElement : 0)) * elements +
         kBytesPerCellBeyondWindow * beyond;
}

}  // namespace pillow
