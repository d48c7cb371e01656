#pragma once
/// @file check_fixtures.hpp
/// The small case the tests of common/check/ break on purpose: a 2x2x2 box
/// in the middle of a 6x6x6 grid.

#include <string>

#include "common/check/report.hpp"
#include "common/kernel/structured_grid.hpp"
#include "common/kernel/uniform_refinement_zone.hpp"

namespace pillow_test {

/// The uniform 6x6x6 grid.
inline const pillow::StructuredGrid<3>& grid666() {
  static const pillow::StructuredGrid<3> grid({6, 6, 6});
  return grid;
}

/// Ω_URZ = cells [2,4)^3 of grid666().
inline pillow::UniformRefinementZone<3> zone666() {
  pillow::UniformRefinementZone<3> z(grid666().extents());
  z.set_box({2, 2, 2}, {4, 4, 4}, true);
  return z;
}

/// Whether report `r`'s first violation mentions `what`.
inline bool mentions(const pillow::check::Report& r, const std::string& what) {
  return r.first.find(what) != std::string::npos;
}

}  // namespace pillow_test
