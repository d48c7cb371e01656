#pragma once
/// @file placement_options.hpp
/// The options of node placement (node_placement.hpp; SPEC §3 "Node
/// placement"), on their own so that RefinementOptions (two_refinement.hpp)
/// carries them without every user of the refinement parsing the placement
/// and pillow headers.

#include "../numerics/local_minimizer.hpp"

namespace pillow {

struct PlacementOptions {
  /// Structured step as a fraction of delta_a(n) in two-refinement (1/2
  /// halves an element); three-refinement takes 2/3 of it (1/3: both faces
  /// of a layer are pillowed, and the duplicates cut it in thirds).
  double rho = 0.5;
  int max_halvings = 6;          ///< validity loop bound (then untangling, node_placement.hpp step 2b)
  int search_sweeps = 3;         ///< quality-search sweeps over the duplicates (0: structured guess only)
  LocalMinimizerOptions search;  ///< per duplicate and sweep
  int repair_sweeps = 5;         ///< sweeps of the low elements' repair (node_placement.hpp step 4; 0: none)
  int repair_iterations = 10;    ///< Newton iterations per node and repair sweep
  /// Step 5 (node_placement.hpp): after the last pass, the elements of the whole mesh still below kRepairBelow take
  /// one more repair (false: every node stays where its pillows left it).
  bool final_repair = true;
  /// Step 6 (placement_patch.hpp), after step 5: the created nodes around the worst elements move together
  /// (false: step 5 is the last).
  bool final_patches = true;
  /// Step 4 accepts no move that lowers the lowest corner moving with the node, nor shortens its shortest edge (step 5
  /// sets it, so that the final repair never lowers the mesh's minimum or its shortest edge).
  bool repair_keeps_lowest = false;
};

}  // namespace pillow
