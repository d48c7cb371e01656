// io/vertex_order.hpp: each format's named permutation lands on the
// corners its manual lists.
#include <doctest/doctest.h>

#include <array>

#include "common/io/vertex_order.hpp"
#include "common/numerics/cube.hpp"

using namespace pillow;


TEST_CASE("VTK order: the permutation lands on the documented VTK_HEXAHEDRON and VTK_QUAD corners") {
  // VTK file formats, linear cells: hexahedron points 0..7 at
  // (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1).
  const int vtk_hex[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const auto p3 = corner_of_format_vertex<3>(VertexOrder::Vtk);
  for (int v = 0; v < 8; ++v)
    for (int d = 0; d < 3; ++d) CHECK(Cube<3>::coordinate(p3[v], d) == vtk_hex[v][d]);
  const auto p2 = corner_of_format_vertex<2>(VertexOrder::Vtk);
  for (int v = 0; v < 4; ++v)
    for (int d = 0; d < 2; ++d) CHECK(Cube<2>::coordinate(p2[v], d) == vtk_hex[v][d]);
  const auto q3 = format_vertex_of_corner<3>(VertexOrder::Vtk);
  for (int c = 0; c < 8; ++c) CHECK(p3[q3[c]] == c);
}

TEST_CASE("vertex orders: each format's named permutation lands on the corners its manual lists") {
  // Hexahedron vertices 0..7 as listed by VTK (VTK_HEXAHEDRON), Gmsh (8-node
  // hexahedron on [-1,1]^3, mapped to [0,1]^3), Abaqus (C3D8) and Exodus II
  // (HEX8): all four manuals give the same list.
  const int hex[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (VertexOrder o : {VertexOrder::Vtk, VertexOrder::Gmsh, VertexOrder::Abaqus, VertexOrder::Exodus}) {
    const auto p3 = corner_of_format_vertex<3>(o);
    const auto q3 = format_vertex_of_corner<3>(o);
    for (int v = 0; v < 8; ++v) {
      for (int d = 0; d < 3; ++d) CHECK(Cube<3>::coordinate(p3[v], d) == hex[v][d]);
      CHECK(q3[p3[v]] == v);
    }
    const auto p2 = corner_of_format_vertex<2>(o);
    for (int v = 0; v < 4; ++v)
      for (int d = 0; d < 2; ++d) CHECK(Cube<2>::coordinate(p2[v], d) == hex[v][d]);
  }
}
