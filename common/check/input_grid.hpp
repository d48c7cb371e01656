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

#include "../kernel/structured_grid.hpp"
#include "../numerics/corner_jacobian.hpp"
#include "report.hpp"

namespace pillow::check {

template <int D>
Report positively_oriented(const StructuredGrid<D>& grid);

extern template Report positively_oriented<2>(const StructuredGrid<2>& grid);
extern template Report positively_oriented<3>(const StructuredGrid<3>& grid);

}  // namespace pillow::check
