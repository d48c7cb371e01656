#pragma once
/// @file worst_patch.hpp
/// The patch step of `--smooth optimize` (issue 14): after the node-by-node
/// sweeps (optimize.hpp) stop, the movable nodes within kPatchRings rings of
/// the worst element move together, by limited-memory BFGS
/// (numerics/worst_patch_descent.hpp, the step placement shares) on the sum of the same objective
/// terms over every corner and hex centre of the elements at them. Moving
/// one node at a time stops where lifting the worst corner needs two
/// neighbours to move at once (a thin transition element whose two long
/// edges at a corner come close to parallel); moving them jointly does not.
///
/// Every constraint of the node-by-node sweeps holds at every accepted
/// iterate: no corner or centre inverts, no edge shrinks below its floor, every
/// centroid stays in its home cell, every sliding node stays in its facet of
/// the original boundary (smoothing_problem.hpp), and the minimum scaled
/// Jacobian of the patch's elements never falls below what it was, so the
/// mesh minimum never falls.

#include <vector>

#include "../numerics/worst_patch_descent.hpp"
#include "optimize.hpp"

namespace pillow {

/// Rings of elements around the worst element whose movable nodes move together.
inline constexpr int kPatchRings = 2;
/// Patches optimised at most, one per round, each around the worst element left.
inline constexpr int kPatchRounds = 64;
/// L-BFGS iterations per patch.
inline constexpr int kPatchIterations = 200;
/// A patch that lifts its minimum by less than this is a failure; the step
/// stops when the worst element's patch fails.
inline constexpr double kPatchGain = 1e-4;

/// Depth of an element's centroid in its home cell (reference coordinates) below which the patch's objective
/// pushes it back in (worst_patch.inl).
inline constexpr double kCellBarrier = 0.05;

/// The patch step.
/// @param p    a smoothing problem after the node-by-node sweeps.
/// @param opt  its objective (opt.objective).
/// @post the mesh minimum scaled Jacobian of p.x is at least what it was.
/// @return patches that lifted their minimum.
template <int D>
int optimize_worst_patches(SmoothingProblem<D>& p, const SmoothOptions& opt);

extern template int optimize_worst_patches<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
extern template int optimize_worst_patches<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);

}  // namespace pillow
