#pragma once
/// @file shrink_set.hpp
/// Selecting the shrink set S of one processed slice pair (thesis §2.2.1,
/// §2.3.1–2.3.3, §3.1; SPEC §1 "Shrink set", "Congruence", "Manifold
/// condition", "Saddle condition").
///
/// S = the elements of the pair's two layers that are in R or share a node
/// with an element of R; then (Alternatives B, C, D) closed across faces
/// normal to the pass axis through elements crossed by the layers' original
/// dual sheets; then repaired until its pillow surface F is a manifold and
/// saddle-free.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "alternative.hpp"
#include "element_marks.hpp"
#include "mesh.hpp"
#include "pillow_surface.hpp"
#include "slice_pair.hpp"
#include "uniform_refinement_zone.hpp"

namespace pillow {

/// How S is gathered from R.
enum class ShrinkSetSelection {
  Element,    ///< SPEC §1 element-level rule (default; reproduces SPEC §2)
  WholeCell,  ///< SPEC §2 option: whole original cells, footprint of R dilated by one cell, same in both layers
};

struct ShrinkSetOptions {
  ShrinkSetSelection selection = ShrinkSetSelection::Element;
  bool congruence = true;
  bool saddle_repair = true;
};

/// One repair of S (SPEC §1: "Report every repair (pass, pair, elements added)").
struct Repair {
  enum class Kind { Manifold, Saddle };
  Kind kind = Kind::Manifold;
  int pass = 0;         ///< 0-based pass
  int first_layer = 0;  ///< the pair's lowest layer
  int nodes = 0;        ///< defective nodes repaired
  int elements_added = 0;
};

/// The shrink set of one pair, with its pillow surface.
struct ShrinkSet {
  SlicePair pair;
  std::vector<ElementId> elements;  ///< increasing ids
  std::vector<Facet> surface;       ///< F, increasing
  std::vector<Repair> repairs;
  std::vector<ElementId> closure;    ///< S before any repair (after the congruence closure), increasing
  std::vector<NodeId> repair_nodes;  ///< every node the repair grew S around (check/pairing_rule.hpp)
  /// Saddle nodes left in F: all of them with saddle repair off; with it on,
  /// those the repair could not remove by growing S within the pair.
  int residual_saddles = 0;
};

/// Select the shrink set of a processed pair.
/// @param candidate_cells  original cells of the pair that may hold R elements
///                         (Ω_URZ cells, and for rule C cells with shrink-set history).
/// @param pass             0-based pass index; rule C counts history of earlier passes only.
/// @param marks            scratch membership, empty on entry, returned holding S.
/// @post every element of S lies in the pair's layers; F is a manifold and,
///       if opt.saddle_repair, saddle-free unless residual_saddles counts the
///       saddles no growth of S within the pair could remove.
template <int D>
ShrinkSet select_shrink_set(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const SlicePair& pair,
                            const std::vector<std::int64_t>& candidate_cells, int pass, RefinementRule rule,
                            const ShrinkSetOptions& opt, Marks& marks);

extern template ShrinkSet select_shrink_set<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz,
                                               const SlicePair& pair, const std::vector<std::int64_t>& candidate_cells,
                                               int pass, RefinementRule rule, const ShrinkSetOptions& opt,
                                               Marks& marks);
extern template ShrinkSet select_shrink_set<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz,
                                               const SlicePair& pair, const std::vector<std::int64_t>& candidate_cells,
                                               int pass, RefinementRule rule, const ShrinkSetOptions& opt,
                                               Marks& marks);

}  // namespace pillow
