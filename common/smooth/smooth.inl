#pragma once
/// @file smooth.inl
/// Body of smooth() (smooth.hpp).

#include "smooth.hpp"

namespace pillow {

template <int D>
SmoothReport smooth(Mesh<D>& mesh, const SmoothOptions& opt) {
  SmoothReport r;
  r.method = opt.method;
  r.scope = opt.scope;
  SmoothingProblem<D> p = smoothing_problem(mesh, opt.scope, &opt.fixed_nodes);
  r.min_scaled_jacobian_before = p.global_min();
  for (std::size_t i = 0; i < p.free.size(); ++i) r.movable_nodes += p.free[i] != 0 || p.slide[i] != 0;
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
  return r;
}

}  // namespace pillow
