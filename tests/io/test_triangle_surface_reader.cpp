// io/triangle_surface_reader.hpp: STL (ASCII, binary) and OBJ, and their errors.
#include <doctest/doctest.h>

#include <cstring>

#include "common/io/triangle_surface_reader.hpp"

using namespace pillow;

namespace triangle_surface_reader_test {

std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
  std::string b(80, ' ');
  auto put32 = [&](std::uint32_t u) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
  };
  put32(static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) put32(0);  // normal
    for (float f : t) {
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      put32(u);
    }
    b += std::string(2, '\0');
  }
  return b;
}

}  // namespace triangle_surface_reader_test

TEST_CASE("STL: ASCII and binary give the same triangle") {
  const std::string ascii =
      "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0.5\n"
      "  endloop\n endfacet\nendsolid t\n";
  const io::TriangleSurface a = io::parse_stl("t.stl", ascii);
  const io::TriangleSurface b =
      io::parse_stl("t.stl", triangle_surface_reader_test::binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0.5f}}));
  REQUIRE(a.triangles.size() == 1);
  REQUIRE(b.triangles.size() == 1);
  for (int v = 0; v < 3; ++v) CHECK(a.points[a.triangles[0][v]] == b.points[b.triangles[0][v]]);
  CHECK(a.points[2].z() == 0.5);
}

TEST_CASE("STL errors name the file and the line") {
  CHECK_THROWS_WITH(io::parse_stl("x.stl", "solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n"),
                    doctest::Contains("x.stl:4: a vertex needs three coordinates"));
  CHECK_THROWS_WITH(io::parse_stl("x.stl", "solid\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
                    doctest::Contains("x.stl:5: a facet's loop has 2 vertices, not 3"));
  CHECK_THROWS_WITH(io::parse_stl("x.stl", "solid\nvertex 0 0 nan\n"), doctest::Contains("not a finite number"));
  CHECK_THROWS_WITH(io::parse_stl("x.stl", "garbage"), doctest::Contains("neither a binary STL"));
  CHECK_THROWS_WITH(io::parse_stl("x.stl", "solid empty\nendsolid empty\n"), doctest::Contains("no triangle"));
  std::string truncated = triangle_surface_reader_test::binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  truncated.resize(truncated.size() - 3);  // no longer 84 + 50 n, and no 'solid': refused
  CHECK_THROWS_WITH(io::parse_stl("x.stl", truncated), doctest::Contains("neither a binary STL"));
}

TEST_CASE("OBJ: faces with texture and normal indices, negative indices, polygons as fans") {
  const io::TriangleSurface s = io::parse_obj(
      "q.obj", "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1/1/1 2/2/1 3//1 -1\ng rest\n");
  CHECK(s.points.size() == 4);
  REQUIRE(s.triangles.size() == 2);
  CHECK(s.triangles[0] == std::array<std::int32_t, 3>{0, 1, 2});
  CHECK(s.triangles[1] == std::array<std::int32_t, 3>{0, 2, 3});
  CHECK_THROWS_WITH(io::parse_obj("q.obj", "v 0 0 0\nf 1 2 3\n"),
                    doctest::Contains("q.obj:2: vertex index '2' is not one of the 1 vertices"));
  CHECK_THROWS_WITH(io::parse_obj("q.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), doctest::Contains("at least three"));
  CHECK_THROWS_WITH(io::parse_obj("q.obj", "v 0 0 0\n"), doctest::Contains("no face"));
}
