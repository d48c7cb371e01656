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

/// Claim C1 (thesis §2.1: pillowing keeps the mesh all-hex): every element
/// has 2^D distinct nodes.
/// @param mesh  any mesh of D-cubes.
/// @return the first element that repeats a node.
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
