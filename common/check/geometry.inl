#pragma once
/// @file geometry.inl
/// Bodies of geometry.hpp: claim C6 and the cell-locality statistics.

#include "geometry.hpp"

namespace pillow::check {

template <int D>
Report geometry_preserved(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  Report r;
  r.claim = Claim::GeometryPreserved;
  const auto& grid = mesh.grid();
  double total = 0;
  const auto domain = static_cast<double>(mesh.window().cell_count());  // the grid's, or a window's (cell_window.hpp)
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> u = parametric_corners(mesh, e);
    total += element_measure<D>(u);
    if (urz.contains(mesh.info(e).cell) && !centroid_in_cell<D>(u, grid.cell_index(mesh.info(e).cell)))
      r.fail("the centroid of element " + std::to_string(e) + " lies outside " + cell_name(grid, mesh.info(e).cell) +
             ", the Ω_URZ cell it descends from");
    for (int f = 0; f < Cube<D>::facets; ++f) {
      if (mesh.across(e, f) || mesh.is_window_face(e, f)) continue;
      // Some domain plane must hold every node of the facet. (Not necessarily
      // the plane of the facet's own axis: a sheared pillow element can turn
      // a facet onto another plane.)
      int axis = -1, side = 0;
      if (!on_one_domain_plane(mesh, mesh.facet_nodes(e, f), kParametricTolerance, axis, side))
        r.fail("facet " + std::to_string(f) + " of element " + std::to_string(e) +
               " has no neighbour but does not lie on a domain boundary plane");
    }
  }
  if (!(std::abs(total - domain) <= kParametricTolerance * domain))
    r.fail("the elements' parametric measure is " + std::to_string(total) + ", the domain's " + std::to_string(domain) +
           ": the boundary moved");
  return r;
}

template <int D>
CellLocality cell_locality(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  CellLocality out;
  const auto& grid = mesh.grid();
  const CellWindow<D>& w = mesh.window();  // the cells beyond a window are the grid's own, exactly tiled
  for (std::int64_t local = 0; local < w.cell_count(); ++local) {
    const Index<D> ci = w.cell_of_local(local);
    const std::int64_t c = grid.cell_id(ci);
    double m = 0;
    for (ElementId e : mesh.elements_of_cell(c)) {
      const CornerPoints<D> u = parametric_corners(mesh, e);
      m += element_measure<D>(u);
      if (!centroid_in_cell<D>(u, ci)) {
        ++out.centroids_outside;
        out.urz_centroids_outside += urz.contains(c);
      }
    }
    out.tiling_defect = std::max(out.tiling_defect, std::abs(m - 1));
    out.untiled_cells += std::abs(m - 1) > kParametricTolerance;
  }
  return out;
}

}  // namespace pillow::check
