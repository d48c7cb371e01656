#pragma once
/// @file geometry.hpp
/// Claim C6 (SPEC §4 "geometry preserved"): the refinement covers exactly
/// the original domain and moves nothing off it.
///
/// Checked in the grid's parametric (index) space, where cell c is the box
/// [c, c+1]^D and every mesh point has exact coordinates (mesh.hpp): the
/// element measures add up to the domain's, prod N_d, and every node of a
/// facet without a neighbour lies on one domain boundary plane; every
/// element descending from an Ω_URZ cell has its centroid in that cell (what
/// lets a checker count a selected cell's elements by centroid). With
/// conformality (C2) and positive Jacobians (C5) the first makes the mesh a
/// tiling of the domain (no gap, no overlap).
///
/// SPEC's stronger "every original cell is exactly tiled by its
/// descendants" cannot hold wherever a duplicate must leave the cells of the
/// shrink-set elements around it (proofs/geometry.md, INTERPRETATIONS.md
/// I12); cell_locality() measures how far it fails.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "../kernel/mesh.hpp"
#include "../numerics/measure.hpp"
#include "../kernel/uniform_refinement_zone.hpp"
#include "parametric.hpp"
#include "report.hpp"

namespace pillow::check {

/// Tolerance on parametric coordinates and measures (index-space units).
inline constexpr double kParametricTolerance = 1e-9;

/// @return the first boundary facet off the boundary, the first Ω_URZ
///         element whose centroid is outside its cell, or a total measure
///         that differs from the domain's.
template <int D>
Report geometry_preserved(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  Report r;
  r.claim = "C6-geometry-preserved";
  const auto& grid = mesh.grid();
  double total = 0, domain = 1;
  for (int d = 0; d < D; ++d) domain *= grid.extent(d);
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> u = parametric_corners(mesh, e);
    total += element_measure<D>(u);
    if (urz.contains(mesh.info(e).cell) && !centroid_in_cell<D>(u, grid.cell_index(mesh.info(e).cell)))
      r.fail("the centroid of element " + std::to_string(e) + " lies outside " + cell_name(grid, mesh.info(e).cell) + ", the Ω_URZ cell it descends from");
    for (int f = 0; f < Cube<D>::facets; ++f) {
      if (mesh.across(e, f)) continue;
      // Some domain plane must hold every node of the facet. (Not necessarily
      // the plane of the facet's own axis: a sheared pillow element can turn
      // a facet onto another plane.)
      int axis = -1, side = 0;
      if (!on_one_domain_plane(mesh, mesh.facet_nodes(e, f), kParametricTolerance, axis, side))
        r.fail("facet " + std::to_string(f) + " of element " + std::to_string(e) + " has no neighbour but does not lie on a domain boundary plane");
    }
  }
  if (!(std::abs(total - domain) <= kParametricTolerance * domain))
    r.fail("the elements' parametric measure is " + std::to_string(total) + ", the domain's " + std::to_string(domain) + ": the boundary moved");
  return r;
}

/// How far the descendants of the original cells are from tiling them
/// exactly (not a claim: proofs/geometry.md).
struct CellLocality {
  double tiling_defect = 0;             ///< max over cells of |sum of its elements' parametric measures - 1|
  std::int64_t untiled_cells = 0;       ///< cells whose defect exceeds kParametricTolerance
  std::int64_t centroids_outside = 0;   ///< elements whose parametric centroid lies outside their own cell
  std::int64_t urz_centroids_outside = 0;  ///< of those, elements of Ω_URZ cells
};

/// @param mesh  a refinement of mesh.grid().
/// @param urz   its Ω_URZ.
/// @return the statistics of CellLocality (parametric space).
template <int D>
CellLocality cell_locality(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  CellLocality out;
  const auto& grid = mesh.grid();
  for (std::int64_t c = 0; c < grid.cell_count(); ++c) {
    const Index<D> ci = grid.cell_index(c);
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
