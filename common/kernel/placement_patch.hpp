#pragma once
/// @file placement_patch.hpp
/// Step 6 of node placement (node_placement.hpp; SPEC §3 "Node placement";
/// issue 14): after the final repair, the nodes the refinement created within
/// one ring of the worst element move together, under placement's rules,
/// then around the next worst element, and so on: the shared patch step of
/// numerics/worst_patch_descent.hpp. Steps 3 to 5 move one node at a time,
/// and stop where lifting the worst corner needs two neighbours to move at
/// once (proofs/jacobian.md); moving them jointly does not.
///
/// Placement's rules, as step 5 keeps them: the grid's nodes never move; every
/// other node moves in parametric space, along the axes on whose grid planes
/// it does not lie, inside its parametric cell (claim C6), its position the
/// grid's map of its parameters; no edge becomes shorter than kMinEdgeKept of
/// the shortest edge at either end when the step starts, nor than the
/// mesh's shortest edge then; no element's lowest scaled corner Jacobian
/// falls below its patch's lowest at the patch's start in physical space
/// (nor, on a grid that is not the uniform one, below the lesser of that in
/// parametric space and kParametricFloor); no hex centre falls below that
/// or its own start, whichever is lower; every element's physical centroid
/// stays in the grid cell whose interior held it, and its parametric one in
/// its original cell's closed box where it was there (claim C6, and the
/// elements per cell `pillowref check` counts by centroid).
///
/// The descent's gradient is analytic (PlacementPatchProblem::gradient: the
/// scaled Jacobians' gradients of numerics/corner_jacobian.hpp, carried to
/// the parameters through the grid map's tangents), not finite differences:
/// 1 + 2k evaluations of every term at a node with k variables became one
/// pass over the patch's elements, and a 3D property case about 3x faster.
/// Where a step would cross a wall the start touches, the variable's slope
/// is 0, as the finite differences made it; where a descent on it still
/// ends early (a corner tied with the patch's minimum), the differences go
/// on for the iterations left (random 10 % of 24³ as placed: 0.3395 with
/// the analytic gradient alone, 0.3487 with the fallback, 0.3488 with the
/// differences alone; 8.9, 9.4 and 11.2 CPU-s).

#include "mesh.hpp"
#include "node_placement.hpp"

namespace pillow {

/// Rings of elements around the worst element whose created nodes move together: one ring lifted random 10 % of
/// a 24³ spherical shell to 0.313 in 36.8 s, two to 0.296 in 47.7 s (the cylindrical shell: 0.259 in 32.1 s, 0.260
/// in 41.8 s; the whole refinement, every claim included).
inline constexpr int kPlacementPatchRings = 1;
/// Patches at most, one per round, each around the worst element left.
inline constexpr int kPlacementPatchRounds = 64;
/// L-BFGS iterations per patch.
inline constexpr int kPlacementPatchIterations = 200;
/// A patch that lifts its minimum by less fails; the step stops when the worst element's fails.
inline constexpr double kPlacementPatchGain = 1e-4;
/// The step stops when the worst element's lowest scaled corner Jacobian is at least this.
inline constexpr double kPlacementPatchEnough = 0.5;
/// The gradient examines a wall (a constraint the objective is +inf beyond) when its slack is below this.
inline constexpr double kPatchWallReach = 1e-3;
/// In parametric space, no corner or hex centre falls below the lesser of this and its patch's lowest at the
/// patch's start (placement's judgement there, PlacementCorners, keeps claim C6 meaningful; nothing after the
/// last pass needs more than validity with room).
inline constexpr double kParametricFloor = 0.1;
/// Depth of a node in its parametric cell (along an axis it moves along) below which the objective pushes it back.
inline constexpr double kParametricCellBarrier = 0.05;

/// Step 6 (file comment), on a finished refinement.
/// @post neither the mesh's lowest scaled corner Jacobian, nor its lowest hex centre, nor its shortest edge is
///       lower than before (in parametric space: nor lower than kParametricFloor where it was above);
///       the grid's nodes have not moved, and every other node is inside its parametric cell and on the grid
///       planes it lay on.
/// @return patches that lifted their minimum by kPlacementPatchGain or more.
template <int D>
int place_worst_patches(Mesh<D>& mesh);

extern template int place_worst_patches<2>(Mesh<2>& mesh);
extern template int place_worst_patches<3>(Mesh<3>& mesh);

}  // namespace pillow
