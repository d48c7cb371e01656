#pragma once
/// @file direction_cone.inl
/// Bodies of cone_centre() and cone_margin_below() (direction_cone.hpp): Frank–Wolfe iterations with exact line
/// search for the point of the normals' convex hull nearest the origin.

#include <algorithm>
#include <cmath>
#include <limits>

#include "direction_cone.hpp"

namespace pillow {

namespace detail {
/// The Frank–Wolfe iterate toward the point of conv(normals, projected on the free axes) nearest the origin,
/// from the first normal, until its optimality condition holds, 2000 iterations, or `stop(w)` is true.
template <int D, class Stop>
Point<D> nearest_hull_point(const std::vector<Point<D>>& normals, unsigned free_axes, Stop&& stop) {
  std::vector<Point<D>> n = normals;
  for (auto& v : n)
    for (int a = 0; a < D; ++a)
      if (!(free_axes >> a & 1)) v[a] = 0;
  Point<D> w = n.front();
  for (int it = 0; it < 2000 && !stop(w); ++it) {
    int best = 0;
    double lo = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(n.size()); ++i)
      if (w.dot(n[i]) < lo) lo = w.dot(n[i]), best = i;
    if (lo >= w.squaredNorm() - 1e-12) break;
    const Point<D> d = n[best] - w;
    const double t = std::clamp(-w.dot(d) / d.squaredNorm(), 0.0, 1.0);
    w += t * d;
  }
  return w;
}

/// cone_centre's answer from the iterate w.
template <int D>
ConeCentre<D> cone_centre_at(const std::vector<Point<D>>& normals, const Point<D>& w) {
  ConeCentre<D> out;
  if (w.norm() < 1e-9) return out;
  out.direction = w.normalized();
  out.margin = std::numeric_limits<double>::infinity();
  for (const auto& v : normals) out.margin = std::min(out.margin, out.direction.dot(v));
  return out;
}
}  // namespace detail

template <int D>
ConeCentre<D> cone_centre(const std::vector<Point<D>>& normals, unsigned free_axes) {
  if (normals.empty()) return {};
  return detail::cone_centre_at<D>(
      normals, detail::nearest_hull_point<D>(normals, free_axes, [](const Point<D>&) { return false; }));
}

template <int D>
bool cone_margin_below(const std::vector<Point<D>>& normals, unsigned free_axes, double threshold) {
  if (normals.empty()) return true;
  // Every iterate lies in the hull, so its length bounds the best margin from above; below the threshold, so is
  // the margin cone_centre would end with.
  bool short_iterate = false;
  const Point<D> w = detail::nearest_hull_point<D>(normals, free_axes, [&](const Point<D>& v) {
    return short_iterate = threshold > 0 && v.squaredNorm() < threshold * threshold;
  });
  return short_iterate || detail::cone_centre_at<D>(normals, w).margin < threshold;
}

}  // namespace pillow
