#pragma once
/// @file solid.hpp
/// The geometry an overlay grid is adapted to (`pillowref adapt
/// --geometry`; README "Adapting an overlay grid"): a union of solids, each
/// an implicit shape with an exact signed distance (negative inside) or a
/// closed triangulated surface.
///
///   sphere:cx,cy,cz,r        |p - c| - r
///   torus:cx,cy,cz,R,r       about the axis z through c: |(|p - c|_xy - R, z - c_z)| - r
///   box:x0,x1,y0,y1,z0,z1    the exact distance to an axis-aligned box
///   circle:cx,cy,r           2D;  box:x0,x1,y0,y1 in 2D
///   FILE.stl, FILE.obj       3D (triangle_solid.hpp)
///
/// The union's signed distance is the minimum of its parts': exact outside
/// and on the surface, a bound inside, which is all cut_by_surface() needs.

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "../io/text_file.hpp"
#include "../numerics/corner_jacobian.hpp"
#include "triangle_solid.hpp"

namespace pillow::geometry {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};
struct Torus {
  Eigen::Vector3d centre;
  double major, minor;
};
struct Box {
  Eigen::Vector3d lo, hi;
};

using Part = std::variant<Sphere, Torus, Box, std::shared_ptr<const TriangleSolid>>;

class Solid {
 public:
  void add(Part p) { parts_.push_back(std::move(p)); }
  bool empty() const { return parts_.empty(); }
  /// Signed distance to the union's surface (negative inside).
  double signed_distance(const Eigen::Vector3d& p) const;
  bool inside(const Eigen::Vector3d& p) const { return signed_distance(p) < 0; }

 private:
  std::vector<Part> parts_;
};

double signed_distance(const Part& part, const Eigen::Vector3d& p);

/// Parse one `--geometry` argument for a D-dimensional grid (2D: circle and 4-number boxes, z = 0).
/// @throws std::invalid_argument naming the argument (or std::runtime_error naming the file).
Part parse_part(const std::string& spec, int dimension, const io::ReadOptions& read = {});

/// Whether the surface passes within a cell: the distance from the cell's
/// centre (the mean of its corners) to the surface is at most the largest
/// distance from that centre to a corner, i.e. the surface meets the ball
/// about the cell that holds its corners.
template <int D>
bool cut_by_surface(const Solid& solid, const CornerPoints<D>& corners) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& x : corners) m.template head<D>() += x / static_cast<double>(corners.size());
  double r = 0;
  for (const auto& x : corners) r = std::max(r, (x - m.template head<D>()).norm());
  return std::abs(solid.signed_distance(m)) <= r;
}

}  // namespace pillow::geometry
