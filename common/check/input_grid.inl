#pragma once
/// @file input_grid.inl
/// Body of positively_oriented() (input_grid.hpp).

#include "input_grid.hpp"

namespace pillow::check {

template <int D>
Report positively_oriented(const StructuredGrid<D>& grid) {
  Report r;
  r.claim = Claim::InputGridOriented;
  for (std::int64_t id = 0; id < grid.cell_count(); ++id) {
    const CornerPoints<D> x = grid_cell_corners(grid, id);
    for (int k = 0; k < Cube<D>::corners; ++k) {
      const double det = corner_determinant<D>(x, k);
      if (std::isinf(det) || !std::isfinite(scaled_corner_jacobian<D>(x, k))) {
        r.fail(cell_name(grid, id) + ": its corner Jacobian at corner " + std::to_string(k) +
               " overflows (node spacing too large for double precision)");
        break;
      }
      if (!(det > 0) || !std::isnormal(det)) {
        r.fail(cell_name(grid, id) + " is inverted or degenerate at its corner " + std::to_string(k));
        break;
      }
    }
  }
  return r;
}

}  // namespace pillow::check
