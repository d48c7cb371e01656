#pragma once
/// @file laplace.hpp
/// Length-weighted Laplacian smoothing (`--smooth laplace`): each movable
/// node goes toward the mean of its edge neighbours weighted by the edge
/// lengths, w_j = |x_j - x_i|, within the axes the boundary rule leaves it
/// (smoothing_problem.hpp). "Smart" acceptance: a move (or its half, or
/// quarter) is taken only when every corner around the node stays valid and
/// the node's local minimum scaled Jacobian stays at least
/// min(its old value, the mesh minimum at the start of the sweep), so the
/// mesh minimum never goes down.

#include <vector>

#include "node_star.hpp"
#include "smooth_options.hpp"

namespace pillow {

/// @return sweeps done.
template <int D>
int laplace_smooth(SmoothingProblem<D>& p, const SmoothOptions& opt);

extern template int laplace_smooth<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
extern template int laplace_smooth<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);

}  // namespace pillow
