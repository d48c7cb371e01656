#pragma once
/// @file jacobian.inl
/// Body of positive_jacobians() (jacobian.hpp): claim C5.

#include "jacobian.hpp"

namespace pillow::check {

template <int D>
Report positive_jacobians(const Mesh<D>& mesh) {
  Report r;
  r.claim = Claim::PositiveJacobians;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> x = corner_points(mesh, e);
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const double det = corner_determinant<D>(x, c);
      if (!(det > 0)) {
        r.fail("element " + std::to_string(e) + " (in " + cell_name(mesh.grid(), mesh.info(e).cell) +
               ") has Jacobian determinant " + std::to_string(det) + " at its corner " + std::to_string(c) + " (node " +
               std::to_string(mesh.element(e)[c]) + ")");
        break;
      }
    }
    if constexpr (D == 3)
      if (const double det = centre_jacobian<D>(x).determinant(); !(det > 0))
        r.fail("element " + std::to_string(e) + " (in " + cell_name(mesh.grid(), mesh.info(e).cell) +
               ") has Jacobian determinant " + number(det) + " at its centre (Verdict's principal axes)");
  }
  return r;
}

}  // namespace pillow::check
