#pragma once
/// @file triangle_solid.hpp
/// A solid bounded by a closed triangulated surface (STL, OBJ;
/// io/triangle_surface_reader.hpp): the distance of a point to the surface
/// (the nearest point of the nearest triangle) and whether the point is
/// inside, by the generalised winding number — the sum of the solid angles
/// the triangles subtend at the point, over 4π (each angle by Van Oosterom
/// and Strackee's formula, IEEE Trans. Biomed. Eng. 30(2), 1983) — which is
/// 1 inside a closed, outward-oriented surface and 0 outside, and still
/// about right for a surface with small holes or either orientation.

#include <Eigen/Core>

#include "../io/triangle_surface_reader.hpp"

namespace pillow::geometry {

/// Closest point of triangle (a, b, c) to p (by the Voronoi regions of its vertices, edges and face).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

/// Solid angle (signed by the triangle's orientation) that triangle (a, b, c) subtends at p.
double solid_angle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c);

class TriangleSolid {
 public:
  explicit TriangleSolid(io::TriangleSurface surface);
  /// Distance from p to the surface, negative inside (|winding number| >= 1/2).
  double signed_distance(const Eigen::Vector3d& p) const;
  /// Generalised winding number at p.
  double winding_number(const Eigen::Vector3d& p) const;
  const io::TriangleSurface& surface() const { return surface_; }

 private:
  io::TriangleSurface surface_;
};

}  // namespace pillow::geometry
