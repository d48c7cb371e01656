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
  for (unsigned f : p.free) r.movable_nodes += f != 0;
  if (opt.method != SmoothMethod::None) {
    r.untangle_left = untangle(p, opt);
    if (opt.method == SmoothMethod::Laplace) r.sweeps = laplace_smooth(p, opt);
    if (opt.method == SmoothMethod::Optimize) r.sweeps = optimize_smooth(p, opt);
  }
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    if (p.x[n] != mesh.x(n)) {
      ++r.moved_nodes;
      mesh.move_physical(n, p.x[n]);
    }
  r.min_scaled_jacobian_after = p.global_min();
  return r;
}

}  // namespace pillow
