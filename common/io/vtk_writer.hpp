#pragma once
/// @file vtk_writer.hpp
/// VTK output (VTK file formats: legacy "simple legacy format" version 4.2
/// and XML UnstructuredGrid .vtu), ASCII or binary (legacy: big-endian
/// blocks; XML: raw appended data, each array zlib-compressed in 32 KiB
/// blocks under a UInt64 header, as VTK's vtkZLibDataCompressor writes it),
/// with named cell data. 2D meshes are written
/// with z = 0. Corner order is converted through vertex_order.hpp.

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "../kernel/mesh.hpp"
#include "../kernel/refinement_window.hpp"
#include "../kernel/uniform_refinement_zone.hpp"
#include "../quality/element_quality.hpp"
#include "binary_data.hpp"
#include "mesh_arrays.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// The refinement's cell data: original_cell, in_urz, created_pass,
/// scaled_jacobian (issue 2).
template <int D>
CellFields cell_fields(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz);

/// The same of a windowed refinement with the cells beyond its window put back
/// (kernel/refinement_window.hpp's whole_mesh()): the whole grid's mesh's fields.
template <int D>
CellFields cell_fields(const WholeMesh<D>& mesh, const UniformRefinementZone<D>& urz);

/// Write a D-cube mesh as a VTK XML UnstructuredGrid document to `o`.
template <int D>
void write_vtu(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii);

/// Write a D-cube mesh as a legacy VTK file (version 4.2, DATASET UNSTRUCTURED_GRID) to `o`.
template <int D>
void write_legacy_vtk(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii);

/// The same documents as strings (tests, small outputs).
template <int D>
std::string to_vtu(const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  std::ostringstream o;
  write_vtu<D>(o, mesh, f, enc);
  return o.str();
}
template <int D>
std::string to_legacy_vtk(const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  std::ostringstream o;
  write_legacy_vtk<D>(o, mesh, f, enc);
  return o.str();
}
template <int D>
std::string to_vtu(const Mesh<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  return to_vtu<D>(MeshArrays<D>{mesh.points(), mesh.elements()}, f, enc);
}
template <int D>
std::string to_legacy_vtk(const Mesh<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  return to_legacy_vtk<D>(MeshArrays<D>{mesh.points(), mesh.elements()}, f, enc);
}

extern template CellFields cell_fields<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
extern template CellFields cell_fields<2>(const WholeMesh<2>& mesh, const UniformRefinementZone<2>& urz);
extern template CellFields cell_fields<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);
extern template CellFields cell_fields<3>(const WholeMesh<3>& mesh, const UniformRefinementZone<3>& urz);
extern template void write_vtu<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f, Encoding enc);
extern template void write_vtu<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f, Encoding enc);
extern template void write_legacy_vtk<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f, Encoding enc);
extern template void write_legacy_vtk<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f, Encoding enc);

}  // namespace pillow::io
