#pragma once
/// @file facet_normals.hpp
/// Inward normals of element facets in parametric space, used to decide the
/// cone of valid directions of a duplicate (SPEC §1 "Saddle condition").

#include <Eigen/Dense>

#include "mesh.hpp"

namespace pillow {

/// Unit normal of facet f of e at its k-th corner (the cross product of the
/// facet's two edges there, in 3D), pointing into e. The pillow element
/// carved from this facet has, at this corner, a Jacobian of the sign of
/// (duplicate - node) . this normal: these normals bound the cone of valid
/// directions exactly, where the facet's mean normal only approximates it
/// on a non-planar facet.
template <int D>
Point<D> inward_corner_normal(const Mesh<D>& mesh, ElementId e, int f, int k, const Point<D>& into) {
  const auto fn = mesh.facet_nodes(e, f);
  Point<D> n;
  if constexpr (D == 2) {
    const Point<D> t = mesh.param(fn[1]) - mesh.param(fn[0]);
    n << -t[1], t[0];
  } else {
    const Eigen::Vector3d a = mesh.param(fn[k ^ 1]) - mesh.param(fn[k]);
    const Eigen::Vector3d b = mesh.param(fn[k ^ 2]) - mesh.param(fn[k]);
    n = a.cross(b);
  }
  if (n.dot(into) < 0) n = -n;
  const double len = n.norm();
  return len > 0 ? Point<D>(n / len) : Point<D>(Point<D>::Zero());
}

/// Unit normal of facet f of e in parametric space, pointing into e: in 3D
/// the cross product of the facet's diagonals (corners 0-3 and 1-2 in bit
/// order), in 2D the edge's normal.
template <int D>
Point<D> inward_facet_normal(const Mesh<D>& mesh, ElementId e, int f) {
  const auto fn = mesh.facet_nodes(e, f);
  Point<D> inside = Point<D>::Zero(), on = Point<D>::Zero();
  for (NodeId v : mesh.element(e)) inside += mesh.param(v);
  for (NodeId v : fn) on += mesh.param(v);
  const Point<D> into = inside / Cube<D>::corners - on / Cube<D>::corners_per_facet;
  if constexpr (D == 2) {
    return inward_corner_normal(mesh, e, f, 0, into);
  } else {
    const Eigen::Vector3d d1 = mesh.param(fn[3]) - mesh.param(fn[0]);
    const Eigen::Vector3d d2 = mesh.param(fn[2]) - mesh.param(fn[1]);
    Point<D> n = d1.cross(d2);
    if (n.dot(into) < 0) n = -n;
    const double len = n.norm();
    return len > 0 ? Point<D>(n / len) : Point<D>(Point<D>::Zero());
  }
}

}  // namespace pillow
