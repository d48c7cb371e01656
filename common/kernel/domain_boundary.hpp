#pragma once
/// @file domain_boundary.hpp
/// The domain boundary (SPEC §3): which plane a facet lies on, and which of
/// a shrink set's boundary-lying faces a pass pillows.

#include "mesh.hpp"
#include "slice_pair.hpp"

namespace pillow {

/// Which domain-boundary plane a facet lies on: axis and side, or axis -1.
struct BoundaryPlane {
  int axis = -1;
  int side = 0;
};

/// The boundary plane holding every node of facet f of e, if any.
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

/// SPEC §3 domain-boundary rule: of the faces of S on the domain boundary,
/// pass d pillows only those normal to d, and only for a full (two-layer)
/// pair; in a one-layer pair none, except when axis d is a single layer
/// thick, then its high face.
inline bool pillow_boundary_face(const SlicePair& pair, int extent, BoundaryPlane plane) {
  if (plane.axis != pair.axis) return false;
  if (pair.layers == 2) return true;
  return extent == 1 && plane.side == 1;
}

}  // namespace pillow
