#pragma once
/// @file smooth.hpp
/// Smoothing a refined mesh (`--smooth none|laplace|optimize`): untangle
/// first when a corner is not positive (untangle.hpp), then the chosen
/// smoother (laplace.hpp, optimize.hpp) on the nodes smoothing_problem.hpp
/// lets move. The thesis smoothed with Cubit's mean-ratio smoother (§3.2,
/// Table 3-1 "after smoothing"); `pillowref table` sets ours beside it.

#include <string>

#include "../kernel/mesh.hpp"
#include "laplace.hpp"
#include "optimize.hpp"
#include "untangle.hpp"

namespace pillow {

struct SmoothReport {
  SmoothMethod method = SmoothMethod::None;
  SmoothScope scope = SmoothScope::Created;
  int sweeps = 0;
  int untangle_left = 0;  ///< elements still inverted after untangling
  double min_scaled_jacobian_before = 0;
  double min_scaled_jacobian_after = 0;
  int movable_nodes = 0;  ///< the whole grid's, on a window too
  int moved_nodes = 0;
  /// On a mesh of a window of its grid: false when a node within one cell of a window side inside the grid moved,
  /// or a worst patch reached one (SmoothingProblem::touched); the whole grid's smoothing might then differ, and
  /// the caller smooths the whole grid's refinement instead. Always true on the whole grid.
  bool window_held = true;
};

/// True when smooth() takes a mesh of a window of its grid with these options and does on it what it does on the
/// whole grid, bit for bit, wherever SmoothReport::window_held (INTERPRETATIONS I31): no fixed nodes, and either
/// scope Created (every created node lies inside a window that held: window_held()) or `optimize`, whose sweeps
/// and patches leave alone a node whose elements are all untouched cells of the grid. `laplace` with scope All
/// moves every node a little (its stopping rule sums over them all), so it takes the whole grid.
inline bool smooths_on_window(const SmoothOptions& opt) {
  return opt.method == SmoothMethod::None ||
         (opt.fixed_nodes.empty() && (opt.scope == SmoothScope::Created || opt.method == SmoothMethod::Optimize));
}

/// Smooth `mesh` in place (physical positions only; node parameters keep
/// the positions placement gave, for the parametric checks of claim C6).
/// @post every boundary node is where the boundary rule allows; when the
///       input had every corner positive, the minimum scaled Jacobian did
///       not go down and every corner is still positive.
template <int D>
SmoothReport smooth(Mesh<D>& mesh, const SmoothOptions& opt);

extern template SmoothReport smooth<2>(Mesh<2>& mesh, const SmoothOptions& opt);
extern template SmoothReport smooth<3>(Mesh<3>& mesh, const SmoothOptions& opt);

}  // namespace pillow
