#pragma once
/// @file abaqus_writer.hpp
/// Abaqus input (.inp) output (Abaqus Keywords Reference: *NODE, *ELEMENT,
/// *ELSET): 1-based node and element labels, CPS4 quads (plane stress) or
/// C3D8 hexes in Abaqus vertex order (vertex_order.hpp), every element in
/// the set ALL, and the Ω_URZ elements in the set URZ when the cell data
/// holds in_urz. Abaqus has no other cell data, so other fields are left out.

#include <algorithm>
#include <ostream>
#include <sstream>
#include <string>

#include "mesh_arrays.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// Write a D-cube mesh as an Abaqus input file to `o`.
template <int D>
void write_abaqus(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f);

template <int D>
std::string to_abaqus(const MeshArrays<D>& mesh, const CellFields& f) {
  std::ostringstream o;
  write_abaqus<D>(o, mesh, f);
  return o.str();
}

extern template void write_abaqus<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f);
extern template void write_abaqus<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f);

}  // namespace pillow::io
