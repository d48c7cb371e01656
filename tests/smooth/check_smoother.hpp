#pragma once
/// @file check_smoother.hpp
/// What every smoother promises (common/smooth/smooth.hpp), checked on a copy
/// of a refined mesh: the minimum scaled Jacobian never drops, the report
/// says the truth, the mesh stays valid and conformal, S1 holds, boundary
/// nodes stay on their planes, nodes on two or more planes and (scope
/// Created) the original nodes stay put, and something moves.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "common/check/conformity.hpp"
#include "common/check/jacobian.hpp"
#include "common/check/smoothing.hpp"
#include "common/smooth/smooth.hpp"
#include "support/mesh_measures.hpp"

namespace pillow_test {

/// Smooth a copy of `refined` with `method` over `scope` and check everything a smoother promises.
template <int D>
void check_smoother(const pillow::Mesh<D>& refined, pillow::SmoothMethod method, pillow::SmoothScope scope) {
  using namespace pillow;
  Mesh<D> mesh = refined;
  SmoothOptions o;
  o.method = method;
  o.scope = scope;
  const std::vector<Point<D>> before = mesh.points();
  const double q0 = min_sj(mesh);
  const SmoothReport r = smooth(mesh, o);
  CAPTURE(std::string(to_string(method)));
  CHECK(min_sj(mesh) >= q0);
  CHECK(r.min_scaled_jacobian_after == doctest::Approx(min_sj(mesh)));
  CHECK(check::positive_jacobians(mesh).ok);
  CHECK(check::conformal(mesh).ok);
  const check::Report s1 = check::smoothing_preserved(before, mesh);
  CHECK_MESSAGE(s1.ok, s1.first);
  const auto& grid = mesh.grid();
  int moved = 0;
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    moved += mesh.x(n) != before[n];
    int planes = 0;
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(n), a, side)) {
          ++planes;
          CHECK(mesh.x(n)[a] == (side ? grid.extent(a) : 0));  // uniform grid: the plane x_a = 0 or n_a
        }
    if (planes >= 2) CHECK(mesh.x(n) == before[n]);
    if (scope == SmoothScope::Created && n < grid.node_count()) CHECK(mesh.x(n) == before[n]);
  }
  CHECK(moved > 0);
}

}  // namespace pillow_test
