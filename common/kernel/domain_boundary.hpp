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

/// The boundary plane holding every node of facet f of e (by their exact
/// parametric coordinates, INTERPRETATIONS I7), if any.
template <int D>
BoundaryPlane boundary_plane_of_facet(const Mesh<D>& mesh, ElementId e, int f);

/// SPEC §3 domain-boundary rule: of the faces of S on the domain boundary,
/// pass d pillows only those normal to d, and only for a full (two-layer)
/// pair; in a one-layer pair none, except when axis d is a single layer
/// thick, then its high face. In three-refinement every layer is a full pair
/// of width 1, so both its faces normal to d are pillowed (INTERPRETATIONS I24).
bool pillow_boundary_face(const SlicePair& pair, int extent, BoundaryPlane plane);

extern template BoundaryPlane boundary_plane_of_facet<2>(const Mesh<2>&, ElementId, int);
extern template BoundaryPlane boundary_plane_of_facet<3>(const Mesh<3>&, ElementId, int);

}  // namespace pillow
