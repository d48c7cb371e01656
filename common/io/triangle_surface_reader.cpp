/// @file triangle_surface_reader.cpp
/// STL and OBJ readers (triangle_surface_reader.hpp).

#include "triangle_surface_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "parse_number.hpp"
#include "printable.hpp"

namespace pillow::io {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double finite_coordinate(const std::string& token, const std::string& where) {
  const auto v = parse_double(token);
  if (!v || !std::isfinite(*v) || std::abs(*v) > 1e100)
    throw std::runtime_error(where + ": coordinate " + excerpt(token) + " is not a finite number");
  return *v;
}

/// The three coordinates after a vertex keyword.
Eigen::Vector3d vertex(std::istream& in, const std::string& where) {
  Eigen::Vector3d x;
  for (int d = 0; d < 3; ++d) {
    std::string t;
    if (!(in >> t)) throw std::runtime_error(where + ": a vertex needs three coordinates");
    x[d] = finite_coordinate(t, where);
  }
  return x;
}

float little_endian_float(const char* p) {
  std::uint32_t u = 0;
  for (int k = 3; k >= 0; --k) u = (u << 8) | static_cast<unsigned char>(p[k]);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

TriangleSurface parse_binary_stl(const std::string& name, const std::string& bytes, std::uint32_t n) {
  TriangleSurface s;
  s.points.reserve(3 * static_cast<std::size_t>(n));
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* p = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // past the normal
    std::array<std::int32_t, 3> tri;
    for (int v = 0; v < 3; ++v) {
      Eigen::Vector3d x;
      for (int d = 0; d < 3; ++d) x[d] = little_endian_float(p + 12 * v + 4 * d);
      if (!x.allFinite())
        throw std::runtime_error(name + ": triangle " + std::to_string(t) + " has a non-finite vertex");
      tri[v] = static_cast<std::int32_t>(s.points.size());
      s.points.push_back(x);
    }
    s.triangles.push_back(tri);
  }
  return s;
}

TriangleSurface parse_ascii_stl(const std::string& name, const std::string& text) {
  TriangleSurface s;
  std::istringstream in(text);
  std::string line;
  std::vector<std::int32_t> loop;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string where = name + ":" + std::to_string(lineno);
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    word = lower(word);
    if (word == "vertex") {
      const Eigen::Vector3d x = vertex(ls, where);
      loop.push_back(static_cast<std::int32_t>(s.points.size()));
      s.points.push_back(x);
    } else if (word == "endloop") {
      if (loop.size() != 3)
        throw std::runtime_error(where + ": a facet's loop has " + std::to_string(loop.size()) +
                                 " vertices, not 3");
      s.triangles.push_back({loop[0], loop[1], loop[2]});
      loop.clear();
    } else if (word != "solid" && word != "facet" && word != "outer" && word != "endfacet" && word != "endsolid") {
      throw std::runtime_error(where + ": unexpected " + excerpt(word) + " in an ASCII STL file");
    }
  }
  if (!loop.empty()) throw std::runtime_error(name + ": the last facet has no endloop (truncated?)");
  return s;
}

}  // namespace

TriangleSurface parse_stl(const std::string& name, const std::string& bytes) {
  TriangleSurface s;
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(bytes[80 + k]);
    if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n)) s = parse_binary_stl(name, bytes, n);
  }
  if (s.triangles.empty()) {
    const std::string head = lower(bytes.substr(0, std::min<std::size_t>(bytes.size(), 512)));
    if (head.find("solid") == std::string::npos)
      throw std::runtime_error(name + ": neither a binary STL (its size is not 84 + 50 x its triangle count) nor an "
                                      "ASCII one (no 'solid')");
    s = parse_ascii_stl(name, bytes);
  }
  if (s.triangles.empty())
    throw std::runtime_error(name + ": no triangle" +
                             (bytes.size() >= 84 ? std::string(" (and not a binary STL either: its size is not 84 + 50 x the "
                                                               "triangle count in bytes 80-83)")
                                                 : std::string()));
  return s;
}

TriangleSurface parse_obj(const std::string& name, const std::string& text) {
  TriangleSurface s;
  std::istringstream in(text);
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string where = name + ":" + std::to_string(lineno);
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (word == "v") {
      const Eigen::Vector3d x = vertex(ls, where);
      s.points.push_back(x);
    } else if (word == "f") {
      std::vector<std::int32_t> face;
      for (std::string t; ls >> t;) {
        const auto v = parse_int64(t.substr(0, t.find('/')));
        const auto n = static_cast<std::int64_t>(s.points.size());
        if (!v || *v == 0 || *v > n || *v < -n)
          throw std::runtime_error(where + ": vertex index " + excerpt(t) + " is not one of the " + std::to_string(n) +
                                   " vertices read so far");
        face.push_back(static_cast<std::int32_t>(*v > 0 ? *v - 1 : n + *v));
      }
      if (face.size() < 3) throw std::runtime_error(where + ": a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < face.size(); ++k) s.triangles.push_back({face[0], face[k], face[k + 1]});
    }  // vt, vn, g, o, s, usemtl, mtllib: not geometry of the solid
  }
  if (s.triangles.empty()) throw std::runtime_error(name + ": no face");
  return s;
}

TriangleSurface read_triangle_surface(const std::string& path, const ReadOptions& opt) {
  const std::string ext = lower(path.size() >= 4 ? path.substr(path.size() - 4) : path);
  if (ext == ".stl") return parse_stl(path, read_whole_file(path, "an STL file", opt));
  if (ext == ".obj") return parse_obj(path, read_whole_file(path, "an OBJ file", opt));
  throw std::runtime_error(path + ": a surface file must be .stl or .obj");
}

}  // namespace pillow::io
