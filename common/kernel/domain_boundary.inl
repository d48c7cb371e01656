#pragma once
/// @file domain_boundary.inl
/// Body of boundary_plane_of_facet() (domain_boundary.hpp).

#include "domain_boundary.hpp"

namespace pillow {

template <int D>
BoundaryPlane boundary_plane_of_facet(const Mesh<D>& mesh, ElementId e, int f) {
  const auto fn = mesh.facet_nodes(e, f);
  for (int b = 0; b < D; ++b)
    for (int s = 0; s < 2; ++s) {
      bool all = true;
      for (NodeId n : fn) all = all && mesh.grid().on_boundary(mesh.param(n), b, s);
      if (all) return {b, s};
    }
  return {};
}

}  // namespace pillow
