#pragma once
/// @file element_quality.hpp
/// Quality of mesh elements: corner points gathered in the internal order and
/// passed to the generic corner loop of corner_jacobian.hpp.

#include "../mesh.hpp"
#include "corner_jacobian.hpp"

namespace pillow {

template <int D>
CornerPoints<D> corner_points(const Mesh<D>& mesh, ElementId e) {
  CornerPoints<D> x;
  const auto& v = mesh.element(e);
  for (int c = 0; c < Cube<D>::corners; ++c) x[c] = mesh.x(v[c]);
  return x;
}

/// Thesis scaled Jacobian (Fig. 1-1) of element e, in physical space.
template <int D>
double element_scaled_jacobian(const Mesh<D>& mesh, ElementId e) {
  return scaled_jacobian<D>(corner_points(mesh, e));
}

}  // namespace pillow
