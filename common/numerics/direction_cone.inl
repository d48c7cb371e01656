#pragma once
/// @file direction_cone.inl
/// Body of cone_centre() (direction_cone.hpp): Frank–Wolfe iterations with
/// exact line search for the point of the normals' convex hull nearest the
/// origin.

#include <algorithm>
#include <cmath>
#include <limits>

#include "direction_cone.hpp"

namespace pillow {

template <int D>
ConeCentre<D> cone_centre(const std::vector<Point<D>>& normals, unsigned free_axes) {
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
