#pragma once
/// @file pillow.hpp
/// Pillowing a shrink set (thesis §2.1, Fig. 2-1; SPEC §1 "Pillowing S"):
/// each node of F gets exactly one duplicate, the elements of S take the
/// duplicates, and each face of F becomes one new element joining the face's
/// original nodes to their duplicates, descending from the original cell of
/// the shrink-set element it was carved from.

#include <algorithm>
#include <vector>

#include "mesh.hpp"
#include "node_placement.hpp"
#include "shrink_set.hpp"
#include "surface_cones.hpp"

namespace pillow {

/// What one pillow did.
struct PillowResult {
  std::vector<ElementId> new_elements;  ///< one per face of F, in F's order
  int duplicated_nodes = 0;
  int invalid_elements =
      0;  ///< elements left with a scaled corner (or hex centre) Jacobian below kMinScaledCorner (10^-3)
};

/// Pillow S along its surface F.
/// @param pass  0-based pass index (recorded as created_pass = pass + 1).
/// @pre  s.surface is the manifold, saddle-free pillow surface of s.elements.
/// @post element_count grows by |F|; every node of F has one duplicate used
///       by all elements of S; all other elements are unchanged.
template <int D>
PillowResult pillow(Mesh<D>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement);

extern template PillowResult pillow<2>(Mesh<2>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement);
extern template PillowResult pillow<3>(Mesh<3>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement);

}  // namespace pillow
