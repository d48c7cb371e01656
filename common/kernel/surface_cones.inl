#pragma once
/// @file surface_cones.inl
/// Body of surface_cones() (surface_cones.hpp).

#include "surface_cones.hpp"

namespace pillow {

template <int D>
SurfaceCones<D> surface_cones(const Mesh<D>& mesh, const std::vector<Facet>& surface) {
  SurfaceCones<D> out;
  for (const Facet& f : surface)
    for (NodeId n : mesh.facet_nodes(f.element, f.facet)) out.nodes.push_back(n);
  std::sort(out.nodes.begin(), out.nodes.end());
  out.nodes.erase(std::unique(out.nodes.begin(), out.nodes.end()), out.nodes.end());
  const std::size_t nn = out.nodes.size();
  out.normals.resize(nn);
  out.faces.resize(nn);
  std::vector<std::uint8_t> covers(nn * 2 * D, 0);
  for (int j = 0; j < static_cast<int>(surface.size()); ++j) {
    const Facet& f = surface[j];
    const Point<D> mean = inward_facet_normal(mesh, f.element, f.facet);
    const bool boundary = !mesh.across(f.element, f.facet).has_value();
    const BoundaryPlane plane = boundary ? boundary_plane_of_facet(mesh, f.element, f.facet) : BoundaryPlane{};
    const auto fn = mesh.facet_nodes(f.element, f.facet);
    for (int k = 0; k < Cube<D>::corners_per_facet; ++k) {
      const int i = out.slot(fn[k]);
      out.normals[i].push_back(inward_corner_normal(mesh, f.element, f.facet, k, mean));
      out.faces[i].push_back(j);
      if (plane.axis >= 0) covers[i * 2 * D + 2 * plane.axis + plane.side] = 1;
    }
  }
  const auto& grid = mesh.grid();
  out.free_axes.assign(nn, (1u << D) - 1);
  for (std::size_t i = 0; i < nn; ++i)
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(out.nodes[i]), a, side) && !covers[i * 2 * D + 2 * a + side])
          out.free_axes[i] &= ~(1u << a);
  return out;
}

}  // namespace pillow
