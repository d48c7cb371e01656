#pragma once
/// @file bounding_box.hpp
/// The axis-aligned box of some points: the one copy used by the inverse
/// map's cheap rejection (multilinear.hpp, inside_element) and the external
/// checks' bucket grid and box tests (check/external/point_location.hpp).

#include <utility>

#include "point.hpp"

namespace pillow {

/// Bounding box of some points, grown by `pad` on every side.
/// @param x    a non-empty range of Point<D> (corners of an element or facet)
/// @param pad  added on every side (0 for the tight box)
/// @return {lo, hi}
template <int D, class Points>
std::pair<Point<D>, Point<D>> bounding_box(const Points& x, double pad) {
  Point<D> lo = x[0], hi = x[0];
  for (const auto& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo - Point<D>::Constant(pad), hi + Point<D>::Constant(pad)};
}

}  // namespace pillow
