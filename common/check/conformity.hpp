#pragma once
/// @file conformity.hpp
/// Claim 2 (thesis §1.2 "Conformal"; SPEC §4): every facet of every element is
/// shared with exactly one other element unless it lies on the domain
/// boundary, no hanging nodes, orientation consistent across shared facets.
/// Also claim 1 (all-quad / all-hex: 2^D distinct nodes per element).

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "../kernel/mesh.hpp"
#include "../kernel/pillow_surface.hpp"
#include "report.hpp"

namespace pillow::check {

/// The C1 bound on edges: no edge of an element shorter than this fraction of
/// the shortest edge of the original cell it descends from (physical space).
/// Two-refinement halves edges and each pass's pillow layer is half a
/// shrink-set element thick, so sound elements stay above 2^-2D of their
/// cell; placement may shorten a layer much further to keep corners valid
/// (node_placement.hpp step 2: 5e-6 of the cell on isolated cells, the worst
/// measured), and this bound, 2^-18 (3.8e-6), is where that becomes a
/// collapse. It is several times above `pillowref check`'s coincidence
/// tolerance (10^-6 of the median edge, itself at most the cell's): a mesh
/// that holds C1 has no nodes `check` would merge. proofs/conformality.md.
inline constexpr double kMinEdgeFraction = 0x1p-18;

/// Claim C1 (thesis §2.1: pillowing keeps the mesh all-hex), with geometry:
/// every element has 2^D distinct nodes at distinct positions, and no edge
/// shorter than kMinEdgeFraction of its original cell's shortest edge.
/// @param mesh  any mesh of D-cubes made from mesh.grid() (element info names the cell).
/// @return the first element that repeats a node or has a collapsed edge.
template <int D>
Report all_cubes(const Mesh<D>& mesh);

/// Claim C2 (thesis §1.2) on a mesh made from a structured grid (domain
/// boundary known from the grid's parametric planes).
/// @param mesh  elements in the Cube<D> bit order.
/// @return the first facet, in sorted node-key order, that is shared by more
///         than two elements, has no neighbour off the domain boundary, or is
///         traversed the same way by its two elements.
template <int D>
Report conformal(const Mesh<D>& mesh);

extern template Report all_cubes<2>(const Mesh<2>& mesh);
extern template Report all_cubes<3>(const Mesh<3>& mesh);
extern template Report conformal<2>(const Mesh<2>& mesh);
extern template Report conformal<3>(const Mesh<3>& mesh);

}  // namespace pillow::check
