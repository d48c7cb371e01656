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
void write_abaqus(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Abaqus);
  o << "*HEADING\npillowref two-refinement by pillowing\n*NODE\n";
  for (std::size_t k = 0; k < mesh.points.size(); ++k) {
    o << k + 1 << ", ";
    write_point<D>(o, mesh.points[k], ", ");
  }
  o << "*ELEMENT, TYPE=" << (D == 2 ? "CPS4" : "C3D8") << ", ELSET=ALL\n";
  for (std::size_t e = 0; e < mesh.cells.size(); ++e) {
    o << e + 1;
    for (int v = 0; v < Cube<D>::corners; ++v) o << ", " << mesh.cells[e][perm[v]] + 1;
    o << "\n";
  }
  const auto urz = std::find_if(f.begin(), f.end(), [](const CellField& a) { return a.name == "in_urz"; });
  if (urz != f.end()) {
    o << "*ELSET, ELSET=URZ\n";
    int on_line = 0;
    for (std::size_t e = 0; e < urz->values.size(); ++e)
      if (urz->values[e] != 0) {
        o << (on_line ? ", " : "") << e + 1;
        if (++on_line == 16) {  // Abaqus data lines hold at most 16 entries
          o << "\n";
          on_line = 0;
        }
      }
    if (on_line) o << "\n";
  }
}

template <int D>
std::string to_abaqus(const MeshArrays<D>& mesh, const CellFields& f) {
  std::ostringstream o;
  write_abaqus<D>(o, mesh, f);
  return o.str();
}

}  // namespace pillow::io
