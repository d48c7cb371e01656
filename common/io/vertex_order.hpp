#pragma once
/// @file vertex_order.hpp
/// Named permutations between the internal Cube<D> bit order and the orders
/// of file formats. Conversions happen only at I/O, through these.
///
/// VTK_QUAD (9) and VTK_HEXAHEDRON (12) list each z-layer's corners
/// counter-clockwise, (0,0),(1,0),(1,1),(0,1), bottom layer first (VTK file
/// formats, "Linear cell types"). Walking a square counter-clockwise visits
/// bit corners in Gray-code order 0,1,3,2, so VTK index v is bit corner
/// gray(v & 3) | (v & ~3). Gmsh's 4-node quad and 8-node hex use the same
/// order (Gmsh reference manual, "Node ordering").

#include <array>

#include "../cube.hpp"

namespace pillow {

/// vtk_from_internal<D>()[v] = internal corner at VTK position v.
template <int D>
constexpr std::array<int, Cube<D>::corners> vtk_from_internal() {
  std::array<int, Cube<D>::corners> p{};
  for (int v = 0; v < Cube<D>::corners; ++v) p[v] = gray(v & 3) | (v & ~3);
  return p;
}

/// internal_from_vtk<D>()[c] = VTK position of internal corner c.
template <int D>
constexpr std::array<int, Cube<D>::corners> internal_from_vtk() {
  std::array<int, Cube<D>::corners> q{};
  const auto p = vtk_from_internal<D>();
  for (int v = 0; v < Cube<D>::corners; ++v) q[p[v]] = v;
  return q;
}

template <int D>
constexpr int vtk_cell_type() { return D == 2 ? 9 : 12; }

static_assert(vtk_from_internal<3>() == std::array<int, 8>{0, 1, 3, 2, 4, 5, 7, 6});
static_assert(vtk_from_internal<2>() == std::array<int, 4>{0, 1, 3, 2});

}  // namespace pillow
