#pragma once
/// @file element_quality.hpp
/// Quality of mesh elements: their corner points (Mesh's corner_points(), in
/// the internal order) passed to the generic corner loop of corner_jacobian.hpp.

#include "../kernel/mesh.hpp"
#include "../numerics/corner_jacobian.hpp"

namespace pillow {

/// Thesis scaled Jacobian (Fig. 1-1) of element e, in physical space.
template <int D>
double element_scaled_jacobian(const Mesh<D>& mesh, ElementId e) {
  return scaled_jacobian<D>(corner_points(mesh, e));
}

}  // namespace pillow
