#pragma once
/// @file direction_cone.hpp
/// The cone of valid directions of a duplicate node (SPEC §1 "Saddle
/// condition"): the directions v with v . N_f > 0 for the inward corner
/// normal N_f of every face of F at the node. Its best direction (the one
/// maximising the smallest v . N_f over unit v) is w / |w| for the point w of
/// the normals' convex hull closest to the origin, and the cone is empty
/// exactly when that point is the origin (Gordan's alternative). The
/// minimum-norm point is found by Frank–Wolfe iterations with exact line
/// search, which stop when w . N_f >= |w|^2 - tol for all f (its optimality
/// condition).

#include <cmath>
#include <limits>
#include <vector>

#include "point.hpp"

namespace pillow {

template <int D>
struct ConeCentre {
  Point<D> direction = Point<D>::Zero();  ///< unit, or zero when the cone is empty
  double margin = -1;                     ///< min_f direction . N_f (cosine to the nearest face plane)
};

/// @param normals    unit inward normals, at least one.
/// @param free_axes  bit a clear: the direction must have a zero a-component
///                   (a duplicate held on a domain plane); the normals are
///                   projected onto the free subspace first.
template <int D>
ConeCentre<D> cone_centre(const std::vector<Point<D>>& normals, unsigned free_axes = (1u << D) - 1) {
  ConeCentre<D> out;
  if (normals.empty()) return out;
  std::vector<Point<D>> n = normals;
  for (auto& v : n)
    for (int a = 0; a < D; ++a)
      if (!(free_axes >> a & 1)) v[a] = 0;
  Point<D> w = n.front();
  for (int it = 0; it < 2000; ++it) {
    int best = 0;
    double lo = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(n.size()); ++i)
      if (w.dot(n[i]) < lo) lo = w.dot(n[i]), best = i;
    if (lo >= w.squaredNorm() - 1e-12) break;
    const Point<D> d = n[best] - w;
    const double t = std::clamp(-w.dot(d) / d.squaredNorm(), 0.0, 1.0);
    w += t * d;
  }
  if (w.norm() < 1e-9) return out;
  out.direction = w.normalized();
  out.margin = std::numeric_limits<double>::infinity();
  for (const auto& v : normals) out.margin = std::min(out.margin, out.direction.dot(v));
  return out;
}

}  // namespace pillow
