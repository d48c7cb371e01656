#pragma once
/// @file input_grid.hpp
/// A user-supplied structured grid must be positively oriented: every corner
/// determinant of every original cell positive (SPEC §1 "Grid"), and a
/// normal floating-point number: a determinant that overflows to infinity
/// (node spacing of 1e120, say) or underflows below the smallest normal
/// double makes every later Jacobian meaningless, so such a grid is refused
/// as well (issue 12).

#include <cmath>
#include <string>

#include "../numerics/corner_jacobian.hpp"
#include "../kernel/structured_grid.hpp"
#include "report.hpp"

namespace pillow::check {

template <int D>
Report positively_oriented(const StructuredGrid<D>& grid) {
  Report r;
  r.claim = "input-grid-oriented";
  for (std::int64_t id = 0; id < grid.cell_count(); ++id) {
    const CornerPoints<D> x = grid_cell_corners(grid, id);
    for (int k = 0; k < Cube<D>::corners; ++k) {
      const double det = corner_determinant<D>(x, k);
      if (std::isinf(det) || !std::isfinite(scaled_corner_jacobian<D>(x, k))) {
        r.fail(cell_name(grid, id) + ": its corner Jacobian at corner " + std::to_string(k) + " overflows (node spacing too large for double precision)");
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
