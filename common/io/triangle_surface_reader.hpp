#pragma once
/// @file triangle_surface_reader.hpp
/// Closed triangulated surfaces for `pillowref adapt --geometry part.stl`:
/// STL, ASCII or binary (the binary layout: an 80-byte header, a uint32
/// triangle count, then per triangle 12 little-endian float32 — normal and
/// three vertices — and a uint16 attribute; a file whose size is exactly
/// 84 + 50 n is binary, anything else is read as ASCII `solid ... facet
/// normal ... outer loop vertex x y z ... endloop endfacet ... endsolid`),
/// and Wavefront OBJ (`v x y z`, `f a b c ...` with `a`, `a/t`, `a//n`,
/// `a/t/n` and negative indices; polygons split into a fan). Every error
/// is one line naming the file and the line (ASCII) or the triangle (binary).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "text_file.hpp"

namespace pillow::io {

struct TriangleSurface {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< indices into points
};

/// Read an STL or OBJ file, by its extension (.stl, .obj, any case).
/// @throws std::runtime_error naming the file: unknown extension, malformed or truncated data, non-finite
///         coordinates, an index out of range, no triangle.
TriangleSurface read_triangle_surface(const std::string& path, const ReadOptions& opt = {});

/// The same on a file's contents (`name` for messages).
TriangleSurface parse_stl(const std::string& name, const std::string& bytes);
TriangleSurface parse_obj(const std::string& name, const std::string& text);

}  // namespace pillow::io
