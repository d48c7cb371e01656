#pragma once
/// @file vtk_writer.hpp
/// VTK output (VTK file formats: legacy "simple legacy format" and XML
/// UnstructuredGrid .vtu), ASCII, with the cell data of issue 2:
/// original_cell, in_urz, created_pass, scaled_jacobian. 2D meshes are written
/// with z = 0. Corner order is converted through vertex_order.hpp.

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "../mesh.hpp"
#include "../quality/element_quality.hpp"
#include "../uniform_refinement_zone.hpp"
#include "atomic_file.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// Per-element values written as cell data.
struct CellFields {
  std::vector<std::int64_t> original_cell;
  std::vector<int> in_urz;
  std::vector<int> created_pass;
  std::vector<double> scaled_jacobian;
};

template <int D>
CellFields cell_fields(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  CellFields f;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    f.original_cell.push_back(mesh.info(e).cell);
    f.in_urz.push_back(urz.contains(mesh.info(e).cell) ? 1 : 0);
    f.created_pass.push_back(mesh.info(e).created_pass);
    f.scaled_jacobian.push_back(element_scaled_jacobian(mesh, e));
  }
  return f;
}

namespace detail {
inline std::ostringstream number_stream() {
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);
  return o;
}
template <int D>
void write_point(std::ostringstream& o, const Point<D>& x) {
  for (int d = 0; d < 3; ++d) o << (d ? " " : "") << (d < D ? x[d] : 0.0);
  o << "\n";
}
}  // namespace detail

/// The mesh as a VTK XML UnstructuredGrid document.
template <int D>
std::string to_vtu(const Mesh<D>& mesh, const CellFields& f) {
  auto o = detail::number_stream();
  const auto perm = vtk_from_internal<D>();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << mesh.node_count() << "\" NumberOfCells=\"" << mesh.element_count() << "\">\n";
  o << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (NodeId n = 0; n < mesh.node_count(); ++n) detail::write_point<D>(o, mesh.x(n));
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    for (int v = 0; v < Cube<D>::corners; ++v) o << (v ? " " : "") << mesh.element(e)[perm[v]];
    o << "\n";
  }
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (ElementId e = 0; e < mesh.element_count(); ++e) o << (static_cast<std::int64_t>(e) + 1) * Cube<D>::corners << "\n";
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (ElementId e = 0; e < mesh.element_count(); ++e) o << vtk_cell_type<D>() << "\n";
  o << "</DataArray>\n</Cells>\n<CellData Scalars=\"scaled_jacobian\">\n";
  auto array = [&](const char* type, const char* name, const auto& values) {
    o << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (const auto& v : values) o << v << "\n";
    o << "</DataArray>\n";
  };
  array("Int64", "original_cell", f.original_cell);
  array("UInt8", "in_urz", f.in_urz);
  array("Int32", "created_pass", f.created_pass);
  array("Float64", "scaled_jacobian", f.scaled_jacobian);
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

/// The mesh as a legacy ASCII VTK file (DATASET UNSTRUCTURED_GRID).
template <int D>
std::string to_legacy_vtk(const Mesh<D>& mesh, const CellFields& f) {
  auto o = detail::number_stream();
  const auto perm = vtk_from_internal<D>();
  o << "# vtk DataFile Version 3.0\npillowref two-refinement by pillowing\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << mesh.node_count() << " double\n";
  for (NodeId n = 0; n < mesh.node_count(); ++n) detail::write_point<D>(o, mesh.x(n));
  o << "CELLS " << mesh.element_count() << " " << static_cast<std::int64_t>(mesh.element_count()) * (Cube<D>::corners + 1) << "\n";
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    o << Cube<D>::corners;
    for (int v = 0; v < Cube<D>::corners; ++v) o << " " << mesh.element(e)[perm[v]];
    o << "\n";
  }
  o << "CELL_TYPES " << mesh.element_count() << "\n";
  for (ElementId e = 0; e < mesh.element_count(); ++e) o << vtk_cell_type<D>() << "\n";
  o << "CELL_DATA " << mesh.element_count() << "\n";
  auto scalars = [&](const char* type, const char* name, const auto& values) {
    o << "SCALARS " << name << " " << type << " 1\nLOOKUP_TABLE default\n";
    for (const auto& v : values) o << v << "\n";
  };
  scalars("long", "original_cell", f.original_cell);
  scalars("unsigned_char", "in_urz", f.in_urz);
  scalars("int", "created_pass", f.created_pass);
  scalars("double", "scaled_jacobian", f.scaled_jacobian);
  return o.str();
}

/// Write by extension: ".vtu" (XML) or ".vtk" (legacy). Throws on any other.
template <int D>
void write_vtk(const std::string& path, const Mesh<D>& mesh, const CellFields& f) {
  auto ends = [&](const std::string& s) { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
  if (ends(".vtu")) write_file_atomically(path, to_vtu(mesh, f));
  else if (ends(".vtk")) write_file_atomically(path, to_legacy_vtk(mesh, f));
  else throw std::runtime_error(path + ": unknown output format (use .vtu or .vtk)");
}

}  // namespace pillow::io
