#pragma once
/// @file vtk_writer.hpp
/// VTK output (VTK file formats: legacy "simple legacy format" and XML
/// UnstructuredGrid .vtu), ASCII, with named cell data (the refinement's:
/// original_cell, in_urz, created_pass, scaled_jacobian; with --metrics every
/// metric of quality/metrics.hpp). 2D meshes are written
/// with z = 0. Corner order is converted through vertex_order.hpp.

#include <cmath>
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

/// One per-element array written as cell data: integers (written without
/// a fraction, as Int64 / long) or reals (Float64 / double).
struct CellField {
  std::string name;
  bool integer = false;
  std::vector<double> values;
};
using CellFields = std::vector<CellField>;

/// The refinement's cell data: original_cell, in_urz, created_pass,
/// scaled_jacobian (issue 2).
template <int D>
CellFields cell_fields(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  CellFields f{{"original_cell", true, {}}, {"in_urz", true, {}}, {"created_pass", true, {}}, {"scaled_jacobian", false, {}}};
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    f[0].values.push_back(static_cast<double>(mesh.info(e).cell));
    f[1].values.push_back(urz.contains(mesh.info(e).cell) ? 1 : 0);
    f[2].values.push_back(mesh.info(e).created_pass);
    f[3].values.push_back(element_scaled_jacobian(mesh, e));
  }
  return f;
}

/// Points and cells (internal corner order) of any D-cube mesh, as written.
template <int D>
struct MeshArrays {
  const std::vector<Point<D>>& points;
  const std::vector<std::array<NodeId, Cube<D>::corners>>& cells;
};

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

namespace detail {
/// Infinite values (the condition number of an inverted element) are written
/// as +-1e30, Verdict's VERDICT_DBL_MAX convention, so that every reader
/// parses them; NaN as 0 is never produced by the metrics.
inline void write_value(std::ostringstream& o, const CellField& f, double v) {
  if (f.integer) o << static_cast<std::int64_t>(v);
  else if (std::isinf(v)) o << (v > 0 ? "1e30" : "-1e30");
  else o << v;
  o << "\n";
}
}  // namespace detail

/// A D-cube mesh as a VTK XML UnstructuredGrid document.
template <int D>
std::string to_vtu(const MeshArrays<D>& mesh, const CellFields& f) {
  auto o = detail::number_stream();
  const auto perm = vtk_from_internal<D>();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << static_cast<std::int64_t>(mesh.points.size()) << "\" NumberOfCells=\"" << static_cast<std::int64_t>(mesh.cells.size()) << "\">\n";
  o << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Point<D>& x : mesh.points) detail::write_point<D>(o, x);
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& cell : mesh.cells) {
    for (int v = 0; v < Cube<D>::corners; ++v) o << (v ? " " : "") << cell[perm[v]];
    o << "\n";
  }
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << (static_cast<std::int64_t>(e) + 1) * Cube<D>::corners << "\n";
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << vtk_cell_type<D>() << "\n";
  o << "</DataArray>\n</Cells>\n<CellData Scalars=\"scaled_jacobian\">\n";
  for (const CellField& a : f) {
    o << "<DataArray type=\"" << (a.integer ? "Int64" : "Float64") << "\" Name=\"" << a.name << "\" format=\"ascii\">\n";
    for (double v : a.values) detail::write_value(o, a, v);
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

/// A D-cube mesh as a legacy ASCII VTK file (DATASET UNSTRUCTURED_GRID).
template <int D>
std::string to_legacy_vtk(const MeshArrays<D>& mesh, const CellFields& f) {
  auto o = detail::number_stream();
  const auto perm = vtk_from_internal<D>();
  o << "# vtk DataFile Version 3.0\npillowref two-refinement by pillowing\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << static_cast<std::int64_t>(mesh.points.size()) << " double\n";
  for (const Point<D>& x : mesh.points) detail::write_point<D>(o, x);
  o << "CELLS " << static_cast<std::int64_t>(mesh.cells.size()) << " " << static_cast<std::int64_t>(mesh.cells.size()) * (Cube<D>::corners + 1) << "\n";
  for (const auto& cell : mesh.cells) {
    o << Cube<D>::corners;
    for (int v = 0; v < Cube<D>::corners; ++v) o << " " << cell[perm[v]];
    o << "\n";
  }
  o << "CELL_TYPES " << static_cast<std::int64_t>(mesh.cells.size()) << "\n";
  for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << vtk_cell_type<D>() << "\n";
  o << "CELL_DATA " << static_cast<std::int64_t>(mesh.cells.size()) << "\n";
  for (const CellField& a : f) {
    o << "SCALARS " << a.name << " " << (a.integer ? "long" : "double") << " 1\nLOOKUP_TABLE default\n";
    for (double v : a.values) detail::write_value(o, a, v);
  }
  return o.str();
}

template <int D>
std::string to_vtu(const Mesh<D>& mesh, const CellFields& f) {
  return to_vtu<D>(MeshArrays<D>{mesh.points(), mesh.elements()}, f);
}
template <int D>
std::string to_legacy_vtk(const Mesh<D>& mesh, const CellFields& f) {
  return to_legacy_vtk<D>(MeshArrays<D>{mesh.points(), mesh.elements()}, f);
}

/// Write by extension: ".vtu" (XML) or ".vtk" (legacy). Throws on any other.
template <int D>
void write_vtk(const std::string& path, const MeshArrays<D>& mesh, const CellFields& f) {
  auto ends = [&](const std::string& s) { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
  if (ends(".vtu")) write_file_atomically(path, to_vtu(mesh, f));
  else if (ends(".vtk")) write_file_atomically(path, to_legacy_vtk(mesh, f));
  else throw std::runtime_error(path + ": unknown output format (use .vtu or .vtk)");
}
template <int D>
void write_vtk(const std::string& path, const Mesh<D>& mesh, const CellFields& f) {
  write_vtk<D>(path, MeshArrays<D>{mesh.points(), mesh.elements()}, f);
}

}  // namespace pillow::io
