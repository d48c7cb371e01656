#pragma once
/// @file facet_normals.inl
/// Bodies of facet_normals.hpp.

#include "facet_normals.hpp"

namespace pillow {

namespace detail {
/// Parametric corner points of facet f of e, in the facet's bit order.
template <int D>
FacetPoints<D> facet_parameters(const Mesh<D>& mesh, ElementId e, int f) {
  const auto fn = mesh.facet_nodes(e, f);
  FacetPoints<D> p;
  for (int k = 0; k < Cube<D>::corners_per_facet; ++k) p[k] = mesh.param(fn[k]);
  return p;
}
/// n turned toward `into` and normalised (zero stays zero).
template <int D>
Point<D> oriented_unit(Point<D> n, const Point<D>& into) {
  if (n.dot(into) < 0) n = -n;
  const double len = n.norm();
  return len > 0 ? Point<D>(n / len) : Point<D>(Point<D>::Zero());
}
}  // namespace detail

template <int D>
Point<D> inward_corner_normal(const Mesh<D>& mesh, ElementId e, int f, int k, const Point<D>& into) {
  return detail::oriented_unit<D>(facet_corner_normal<D>(detail::facet_parameters(mesh, e, f), k), into);
}

template <int D>
Point<D> inward_facet_normal(const Mesh<D>& mesh, ElementId e, int f) {
  const auto fn = mesh.facet_nodes(e, f);
  Point<D> inside = Point<D>::Zero(), on = Point<D>::Zero();
  for (NodeId v : mesh.element(e)) inside += mesh.param(v);
  for (NodeId v : fn) on += mesh.param(v);
  const Point<D> into = inside / Cube<D>::corners - on / Cube<D>::corners_per_facet;
  return detail::oriented_unit<D>(facet_mean_normal<D>(detail::facet_parameters(mesh, e, f)), into);
}

}  // namespace pillow
