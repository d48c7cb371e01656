#pragma once
/// @file facet_normal.hpp
/// Normals of the facets of a D-cube, from the facet's 2^(D-1) corner points
/// in the facet's own bit order (Cube<D>::facet_corner): the one copy used by
/// the kernel (parametric cones of valid directions), the external checks
/// (which side of a face is outside) and the 3D pictures (shading, culling).
/// Neither is normalised; callers orient them by a point known to be inside.

#include <array>

#include <Eigen/Geometry>

#include "point.hpp"

namespace pillow {

/// A facet's corner points, in the facet's own bit order.
template <int D>
using FacetPoints = std::array<Point<D>, (1 << (D - 1))>;

/// Normal at the facet's k-th corner: in 3D the cross product of the two
/// facet edges there, (p[k^1] - p[k]) x (p[k^2] - p[k]); in 2D the edge's
/// perpendicular (-(p1 - p0)_y, (p1 - p0)_x), whatever k.
template <int D>
Point<D> facet_corner_normal(const FacetPoints<D>& p, int k) {
  if constexpr (D == 2) {
    const Point<D> t = p[1] - p[0];
    return Point<D>(-t[1], t[0]);
  } else {
    return (p[k ^ 1] - p[k]).cross(p[k ^ 2] - p[k]);
  }
}

/// Mean normal: in 3D the cross product of the diagonals, (p3 - p0) x (p2 - p1)
/// (twice the mean of the corner normals of a bilinear patch); in 2D the
/// edge's perpendicular.
template <int D>
Point<D> facet_mean_normal(const FacetPoints<D>& p) {
  if constexpr (D == 2) {
    return facet_corner_normal<D>(p, 0);
  } else {
    return (p[3] - p[0]).cross(p[2] - p[1]);
  }
}

}  // namespace pillow
