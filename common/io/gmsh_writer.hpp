#pragma once
/// @file gmsh_writer.hpp
/// Gmsh MSH 4.1 ASCII output (Gmsh reference manual, "MSH file format"):
/// one entity of the mesh's dimension holding every node and element (4-node
/// quadrangles, type 3, or 8-node hexahedra, type 5; Gmsh vertex order
/// through vertex_order.hpp), node and element tags 1-based, and each cell
/// field as an $ElementData view named by its string tag.

#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

#include "mesh_arrays.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// Write a D-cube mesh as MSH 4.1 ASCII to `o`.
template <int D>
void write_gmsh(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f);

template <int D>
std::string to_gmsh(const MeshArrays<D>& mesh, const CellFields& f) {
  std::ostringstream o;
  write_gmsh<D>(o, mesh, f);
  return o.str();
}

extern template void write_gmsh<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f);
extern template void write_gmsh<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f);

}  // namespace pillow::io
