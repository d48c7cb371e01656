/// @file solid.cpp
/// Signed distances and `--geometry` parsing (solid.hpp).

#include "solid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "../io/parse_number.hpp"
#include "../io/printable.hpp"

namespace pillow::geometry {

namespace {

std::vector<double> numbers(const std::string& body, const std::string& where) {
  std::vector<double> v;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = body.find(',', at);
    const std::string t = body.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    const auto x = io::parse_double(t);
    if (!x || !std::isfinite(*x)) throw std::invalid_argument(where + ": " + io::excerpt(t) + " is not a finite number");
    v.push_back(*x);
    if (comma == std::string::npos) return v;
    at = comma + 1;
  }
}

void need(const std::vector<double>& v, std::size_t n, const std::string& where, const std::string& form) {
  if (v.size() != n)
    throw std::invalid_argument(where + ": expected " + form + " (" + std::to_string(n) + " numbers), got " +
                                std::to_string(v.size()));
}

}  // namespace

double signed_distance(const Part& part, const Eigen::Vector3d& p) {
  struct Visit {
    const Eigen::Vector3d& p;
    double operator()(const Sphere& s) const { return (p - s.centre).norm() - s.radius; }
    double operator()(const Torus& t) const {
      const Eigen::Vector3d q = p - t.centre;
      return std::hypot(std::hypot(q.x(), q.y()) - t.major, q.z()) - t.minor;
    }
    double operator()(const Box& b) const {
      const Eigen::Vector3d q = (p - (b.lo + b.hi) / 2).cwiseAbs() - (b.hi - b.lo) / 2;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    double operator()(const std::shared_ptr<const TriangleSolid>& t) const { return t->signed_distance(p); }
  };
  return std::visit(Visit{p}, part);
}

double Solid::signed_distance(const Eigen::Vector3d& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Part& part : parts_) d = std::min(d, geometry::signed_distance(part, p));
  return d;
}

Part parse_part(const std::string& spec, int dimension, const io::ReadOptions& read) {
  const std::string where = "--geometry " + io::printable(spec, 80);
  const auto colon = spec.find(':');
  const std::string kind = colon == std::string::npos ? "" : spec.substr(0, colon);
  const std::string body = colon == std::string::npos ? "" : spec.substr(colon + 1);
  auto positive = [&](double r, const char* what) {
    if (!(r > 0)) throw std::invalid_argument(where + ": the " + std::string(what) + " must be positive");
  };
  if (dimension == 2) {
    if (kind == "circle") {
      const auto v = numbers(body, where);
      need(v, 3, where, "circle:cx,cy,r");
      positive(v[2], "radius");
      return Sphere{{v[0], v[1], 0}, v[2]};
    }
    if (kind == "box") {
      const auto v = numbers(body, where);
      need(v, 4, where, "box:x0,x1,y0,y1 in 2D");
      if (!(v[0] < v[1] && v[2] < v[3])) throw std::invalid_argument(where + ": a box needs x0 < x1 and y0 < y1");
      return Box{{v[0], v[2], -1e300}, {v[1], v[3], 1e300}};  // unbounded in z: the 2D distance
    }
    throw std::invalid_argument(where + ": a 2D geometry is circle:cx,cy,r or box:x0,x1,y0,y1");
  }
  if (kind == "sphere") {
    const auto v = numbers(body, where);
    need(v, 4, where, "sphere:cx,cy,cz,r");
    positive(v[3], "radius");
    return Sphere{{v[0], v[1], v[2]}, v[3]};
  }
  if (kind == "torus") {
    const auto v = numbers(body, where);
    need(v, 5, where, "torus:cx,cy,cz,R,r");
    positive(v[4], "tube radius r");
    if (!(v[3] > v[4])) throw std::invalid_argument(where + ": the ring radius R must exceed the tube radius r");
    return Torus{{v[0], v[1], v[2]}, v[3], v[4]};
  }
  if (kind == "box") {
    const auto v = numbers(body, where);
    need(v, 6, where, "box:x0,x1,y0,y1,z0,z1");
    if (!(v[0] < v[1] && v[2] < v[3] && v[4] < v[5]))
      throw std::invalid_argument(where + ": a box needs x0 < x1, y0 < y1 and z0 < z1");
    return Box{{v[0], v[2], v[4]}, {v[1], v[3], v[5]}};
  }
  const std::string lower_ext = [&] {
    std::string e = spec.size() >= 4 ? spec.substr(spec.size() - 4) : "";
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
  }();
  if (lower_ext == ".stl" || lower_ext == ".obj")
    return std::make_shared<const TriangleSolid>(io::read_triangle_surface(spec, read));
  throw std::invalid_argument(where + ": expected sphere:, torus:, box: or an .stl or .obj file");
}

}  // namespace pillow::geometry
