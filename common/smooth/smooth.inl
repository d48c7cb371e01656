#pragma once
/// @file smooth.inl
/// Body of smooth() (smooth.hpp).

#include "smooth.hpp"

namespace pillow {

namespace detail {

/// True when node n of a mesh of a window lies within one cell of a side of the window inside the grid: on it,
/// or a node of a cell along it.
template <int D>
bool near_window_side(const Mesh<D>& mesh, NodeId n) {
  const CellWindow<D>& w = mesh.window();
  const Point<D>& u = mesh.param(n);
  for (int d = 0; d < D; ++d)
    if ((w.lo[d] > 0 && u[d] - w.lo[d] <= 1) || (w.hi[d] < mesh.grid().extent(d) && w.hi[d] - u[d] <= 1)) return true;
  return false;
}

/// The grid's nodes beyond the window's that the boundary rule lets move with scope All on a uniform grid:
/// those on at most one side of the grid (smoothing_problem.hpp), less the window's own.
template <int D>
std::int64_t movable_beyond_window(const StructuredGrid<D>& grid, const SmoothingProblem<D>& p, const Mesh<D>& mesh) {
  std::int64_t none = 1, one = 0;  // grid nodes on no side, on exactly one side
  for (int a = 0; a < D; ++a) {
    const std::int64_t inner = grid.extent(a) - 1;  // node indices 1 .. extent - 1
    one = one * inner + 2 * none;
    none *= inner;
  }
  std::int64_t in_window = 0;
  for (NodeId n = 0; n < mesh.original_node_count(); ++n)
    in_window += p.free[static_cast<std::size_t>(n)] != 0 || p.slide[static_cast<std::size_t>(n)] != 0;
  return none + one - in_window;
}

}  // namespace detail

template <int D>
SmoothReport smooth(Mesh<D>& mesh, const SmoothOptions& opt) {
  const bool windowed = !mesh.window().is_whole(mesh.grid().extents());
  if (windowed && !smooths_on_window(opt))
    throw std::logic_error("smoothing a mesh of a window of its grid with options that move nodes beyond it");
  SmoothReport r;
  r.method = opt.method;
  r.scope = opt.scope;
  SmoothingProblem<D> p = smoothing_problem(mesh, opt.scope, &opt.fixed_nodes);
  r.min_scaled_jacobian_before = p.global_min();
  for (std::size_t i = 0; i < p.free.size(); ++i) r.movable_nodes += p.free[i] != 0 || p.slide[i] != 0;
  if (windowed && opt.scope == SmoothScope::All)
    r.movable_nodes += static_cast<int>(detail::movable_beyond_window(mesh.grid(), p, mesh));
  if (opt.method != SmoothMethod::None) {
    r.untangle_left = untangle(p, opt);
    if (opt.method == SmoothMethod::Laplace) r.sweeps = laplace_smooth(p, opt);
    if (opt.method == SmoothMethod::Optimize) r.sweeps = optimize_smooth(p, opt);
  }
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    if (p.x[n] != mesh.x(n)) {
      ++r.moved_nodes;
      if (p.slide[static_cast<std::size_t>(n)])
        mesh.place(n, p.u[n]);  // on the original boundary: its parametric position, which the map took to x
      else
        mesh.move_physical(n, p.x[n]);
    }
  r.min_scaled_jacobian_after = p.global_min();
  if (windowed)
    for (NodeId n = 0; n < mesh.node_count() && r.window_held; ++n)
      r.window_held = !(p.touched[static_cast<std::size_t>(n)] && detail::near_window_side(mesh, n));
  return r;
}

}  // namespace pillow
