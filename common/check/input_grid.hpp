#pragma once
/// @file input_grid.hpp
/// A user-supplied structured grid must be positively oriented: every corner
/// determinant of every original cell positive (SPEC §1 "Grid").

#include <string>

#include "../quality/corner_jacobian.hpp"
#include "../structured_grid.hpp"
#include "report.hpp"

namespace pillow::check {

template <int D>
Report positively_oriented(const StructuredGrid<D>& grid) {
  Report r;
  r.claim = "input-grid-oriented";
  for (std::int64_t id = 0; id < grid.cell_count(); ++id) {
    const CornerPoints<D> x = grid_cell_corners(grid, id);
    for (int k = 0; k < Cube<D>::corners; ++k)
      if (!(corner_determinant<D>(x, k) > 0)) {
        r.fail(cell_name(grid, id) + " is inverted or degenerate at its corner " + std::to_string(k));
        break;
      }
  }
  return r;
}

}  // namespace pillow::check
