#pragma once
/// @file facet_normals.hpp
/// Inward normals of element facets in parametric space, used to decide the
/// cone of valid directions of a duplicate (SPEC §1 "Saddle condition"); the
/// normals themselves are numerics/facet_normal.hpp's.

#include "../numerics/facet_normal.hpp"
#include "mesh.hpp"

namespace pillow {

/// Unit normal of facet f of e at its k-th corner (the cross product of the
/// facet's two edges there, in 3D), pointing to the side of `into`. The
/// pillow element carved from this facet has, at this corner, a Jacobian of
/// the sign of (duplicate - node) . this normal: these normals bound the
/// cone of valid directions exactly, where the facet's mean normal only
/// approximates it on a non-planar facet. Zero for a degenerate facet.
template <int D>
Point<D> inward_corner_normal(const Mesh<D>& mesh, ElementId e, int f, int k, const Point<D>& into);

/// Unit mean normal of facet f of e in parametric space, pointing into e
/// (in 3D the cross product of the facet's diagonals, in 2D the edge's normal).
template <int D>
Point<D> inward_facet_normal(const Mesh<D>& mesh, ElementId e, int f);

extern template Point<2> inward_corner_normal<2>(const Mesh<2>&, ElementId, int, int, const Point<2>&);
extern template Point<3> inward_corner_normal<3>(const Mesh<3>&, ElementId, int, int, const Point<3>&);
extern template Point<2> inward_facet_normal<2>(const Mesh<2>&, ElementId, int);
extern template Point<3> inward_facet_normal<3>(const Mesh<3>&, ElementId, int);

}  // namespace pillow
