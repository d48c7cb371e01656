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
#include "../kernel/uniform_refinement_zone.hpp"
#include "../numerics/multilinear.hpp"
#include "parametric.hpp"
#include "report.hpp"

namespace pillow::check {

/// Tolerance on parametric coordinates and measures (index-space units).
inline constexpr double kParametricTolerance = 1e-9;

/// @return the first boundary facet off the boundary, the first Ω_URZ
///         element whose centroid is outside its cell, or a total measure
///         that differs from the domain's.
template <int D>
Report geometry_preserved(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz);

/// How far the descendants of the original cells are from tiling them
/// exactly (not a claim: proofs/geometry.md).
struct CellLocality {
  double tiling_defect = 0;                ///< max over cells of |sum of its elements' parametric measures - 1|
  std::int64_t untiled_cells = 0;          ///< cells whose defect exceeds kParametricTolerance
  std::int64_t centroids_outside = 0;      ///< elements whose parametric centroid lies outside their own cell
  std::int64_t urz_centroids_outside = 0;  ///< of those, elements of Ω_URZ cells
};

/// @param mesh  a refinement of mesh.grid().
/// @param urz   its Ω_URZ.
/// @return the statistics of CellLocality (parametric space).
template <int D>
CellLocality cell_locality(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz);

extern template Report geometry_preserved<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
extern template Report geometry_preserved<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);
extern template CellLocality cell_locality<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
extern template CellLocality cell_locality<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);

}  // namespace pillow::check
