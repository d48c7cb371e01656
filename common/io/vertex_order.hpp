#pragma once
/// @file vertex_order.hpp
/// Named permutations between the internal Cube<D> bit order (corner c has
/// x_d = (c >> d) & 1) and the vertex orders of the file formats. Every
/// reader and writer converts through these, and only at I/O.
///
/// The four formats agree on linear quads and hexes: each z-layer's corners
/// counter-clockwise, (0,0),(1,0),(1,1),(0,1), bottom layer first, so that
/// the element has positive volume:
///  - VTK: VTK_QUAD (9), VTK_HEXAHEDRON (12) (VTK file formats, "Linear cell types");
///  - Gmsh: 4-node quadrangle (type 3), 8-node hexahedron (type 5) (Gmsh
///    reference manual, "Node ordering": v0..v3 on ζ = -1, v4..v7 on ζ = +1);
///  - Abaqus: CPS4 / C3D8 (Abaqus Analysis User's Guide, "Three-dimensional
///    solid element library": nodes 1-4 face 1, 5-8 face 2, same sense);
///  - Exodus II: QUAD4 / HEX8 (Exodus II manual, "Element node ordering").
/// Walking a square counter-clockwise visits bit corners in Gray-code order
/// 0,1,3,2, so format vertex v is bit corner gray(v & 3) | (v & ~3).
/// tests/test_mesh_io.cpp checks each against the coordinates its manual lists.

#include <array>

#include "../numerics/cube.hpp"

namespace pillow {

enum class VertexOrder { Vtk, Gmsh, Abaqus, Exodus };

/// Entry v = the internal corner at vertex v of the format's element.
template <int D>
constexpr std::array<int, Cube<D>::corners> corner_of_format_vertex(VertexOrder) {
  std::array<int, Cube<D>::corners> p{};
  for (int v = 0; v < Cube<D>::corners; ++v) p[v] = gray(v & 3) | (v & ~3);
  return p;
}

/// Entry c = the format's vertex of internal corner c (the inverse).
template <int D>
constexpr std::array<int, Cube<D>::corners> format_vertex_of_corner(VertexOrder order) {
  std::array<int, Cube<D>::corners> q{};
  const auto p = corner_of_format_vertex<D>(order);
  for (int v = 0; v < Cube<D>::corners; ++v) q[p[v]] = v;
  return q;
}

template <int D>
constexpr int vtk_cell_type() {
  return D == 2 ? 9 : 12;
}

static_assert(corner_of_format_vertex<3>(VertexOrder::Vtk) == std::array<int, 8>{0, 1, 3, 2, 4, 5, 7, 6});
static_assert(corner_of_format_vertex<2>(VertexOrder::Gmsh) == std::array<int, 4>{0, 1, 3, 2});

namespace io {
/// The readers' form of a permutation: both dimensions at once.
inline std::array<int, 4> corners_2d(VertexOrder o) { return corner_of_format_vertex<2>(o); }
inline std::array<int, 8> corners_3d(VertexOrder o) { return corner_of_format_vertex<3>(o); }
}  // namespace io

}  // namespace pillow
