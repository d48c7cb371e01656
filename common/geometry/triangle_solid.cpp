/// @file triangle_solid.cpp
/// Distance and winding number of a triangulated solid (triangle_solid.hpp).

#include "triangle_solid.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace pillow::geometry {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  // Barycentric regions: vertex a, b, c; edge ab, ac, bc; the face.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double sum = va + vb + vc;
  if (!(sum > 0)) return a;  // a degenerate triangle: its vertex a
  return a + ab * (vb / sum) + ac * (vc / sum);
}

double solid_angle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double num = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2 * std::atan2(num, den);
}

TriangleSolid::TriangleSolid(io::TriangleSurface surface) : surface_(std::move(surface)) {}

double TriangleSolid::winding_number(const Eigen::Vector3d& p) const {
  constexpr double kFourPi = 4 * 3.14159265358979323846;
  double w = 0;
  for (const auto& t : surface_.triangles)
    w += solid_angle(p, surface_.points[t[0]], surface_.points[t[1]], surface_.points[t[2]]);
  return w / kFourPi;
}

double TriangleSolid::signed_distance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : surface_.triangles) {
    const Eigen::Vector3d q =
        closest_point_on_triangle(p, surface_.points[t[0]], surface_.points[t[1]], surface_.points[t[2]]);
    best = std::min(best, (q - p).squaredNorm());
  }
  const double d = std::sqrt(best);
  return std::abs(winding_number(p)) >= 0.5 ? -d : d;
}

}  // namespace pillow::geometry
