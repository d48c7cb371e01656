#pragma once
/// @file parametric.inl
/// Bodies of parametric.hpp.

#include "parametric.hpp"

namespace pillow::check {

template <int D>
CornerPoints<D> parametric_corners(const Mesh<D>& mesh, ElementId e) {
  CornerPoints<D> u;
  for (int k = 0; k < Cube<D>::corners; ++k) u[k] = mesh.param(mesh.element(e)[k]);
  return u;
}

template <int D>
bool centroid_in_cell(const CornerPoints<D>& u, const Index<D>& cell) {
  Point<D> centroid = Point<D>::Zero();
  for (const Point<D>& p : u) centroid += p / Cube<D>::corners;
  for (int d = 0; d < D; ++d)
    if (!(centroid[d] >= cell[d] && centroid[d] <= cell[d] + 1)) return false;
  return true;
}

}  // namespace pillow::check
