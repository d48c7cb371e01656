#pragma once
/// @file abaqus_writer.inl
/// Body of write_abaqus() (abaqus_writer.hpp).

#include "abaqus_writer.hpp"

namespace pillow::io {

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

}  // namespace pillow::io
