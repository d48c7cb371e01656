#pragma once
/// @file vtk_writer.hpp
/// VTK output (VTK file formats: legacy "simple legacy format" version 4.2
/// and XML UnstructuredGrid .vtu), ASCII or binary (legacy: big-endian
/// blocks; XML: inline base64 of a UInt64 size header and the data, encoded
/// as two streams as VTK does), with named cell data. 2D meshes are written
/// with z = 0. Corner order is converted through vertex_order.hpp.

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "../mesh.hpp"
#include "../quality/element_quality.hpp"
#include "../uniform_refinement_zone.hpp"
#include "binary_data.hpp"
#include "mesh_arrays.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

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

namespace detail {
/// Infinite values (the condition number of an inverted element) are written
/// as +-1e30, Verdict's VERDICT_DBL_MAX convention, so that every reader
/// parses them.
inline double finite_value(double v) { return std::isinf(v) ? (v > 0 ? 1e30 : -1e30) : v; }

inline void write_value(std::ostringstream& o, const CellField& f, double v) {
  if (f.integer) o << static_cast<std::int64_t>(v);
  else o << finite_value(v);
  o << "\n";
}

/// Base64 of a UInt64 byte count and then of the data (two streams, as VTK writes them).
inline std::string vtu_binary(const Bytes& data) {
  Bytes header;
  append_little_endian<std::uint64_t>(header, data.size());
  return base64_encode(header) + base64_encode(data);
}
}  // namespace detail

/// A D-cube mesh as a VTK XML UnstructuredGrid document.
template <int D>
std::string to_vtu(const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  auto o = number_stream();
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc == Encoding::Binary;
  const char* format = bin ? "binary" : "ascii";
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << static_cast<std::int64_t>(mesh.points.size()) << "\" NumberOfCells=\"" << static_cast<std::int64_t>(mesh.cells.size()) << "\">\n";
  o << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"" << format << "\">\n";
  if (bin) {
    Bytes b;
    for (const Point<D>& x : mesh.points)
      for (int d = 0; d < 3; ++d) append_little_endian<double>(b, d < D ? x[d] : 0.0);
    o << detail::vtu_binary(b) << "\n";
  } else {
    for (const Point<D>& x : mesh.points) write_point<D>(o, x);
  }
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"" << format << "\">\n";
  if (bin) {
    Bytes con, off, types;
    for (std::size_t e = 0; e < mesh.cells.size(); ++e) {
      for (int v = 0; v < Cube<D>::corners; ++v) append_little_endian<std::int64_t>(con, mesh.cells[e][perm[v]]);
      append_little_endian<std::int64_t>(off, static_cast<std::int64_t>(e + 1) * Cube<D>::corners);
      types.push_back(static_cast<unsigned char>(vtk_cell_type<D>()));
    }
    o << detail::vtu_binary(con) << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">\n" << detail::vtu_binary(off)
      << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">\n" << detail::vtu_binary(types) << "\n";
  } else {
    for (const auto& cell : mesh.cells) {
      for (int v = 0; v < Cube<D>::corners; ++v) o << (v ? " " : "") << cell[perm[v]];
      o << "\n";
    }
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << (static_cast<std::int64_t>(e) + 1) * Cube<D>::corners << "\n";
    o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << vtk_cell_type<D>() << "\n";
  }
  o << "</DataArray>\n</Cells>\n<CellData" << (f.empty() ? "" : " Scalars=\"" + f.back().name + "\"") << ">\n";
  for (const CellField& a : f) {
    o << "<DataArray type=\"" << (a.integer ? "Int64" : "Float64") << "\" Name=\"" << a.name << "\" format=\"" << format << "\">\n";
    if (bin) {
      Bytes b;
      for (double v : a.values) {
        if (a.integer) append_little_endian<std::int64_t>(b, static_cast<std::int64_t>(v));
        else append_little_endian<double>(b, detail::finite_value(v));
      }
      o << detail::vtu_binary(b) << "\n";
    } else {
      for (double v : a.values) detail::write_value(o, a, v);
    }
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

/// A D-cube mesh as a legacy VTK file (version 4.2, DATASET UNSTRUCTURED_GRID).
template <int D>
std::string to_legacy_vtk(const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  auto o = number_stream();
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc == Encoding::Binary;
  auto block = [&](const Bytes& b) {  // a binary block and the newline after it
    o.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    o << "\n";
  };
  o << "# vtk DataFile Version 4.2\npillowref two-refinement by pillowing\n" << (bin ? "BINARY" : "ASCII") << "\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << static_cast<std::int64_t>(mesh.points.size()) << " double\n";
  if (bin) {
    Bytes b;
    for (const Point<D>& x : mesh.points)
      for (int d = 0; d < 3; ++d) append_big_endian<double>(b, d < D ? x[d] : 0.0);
    block(b);
  } else {
    for (const Point<D>& x : mesh.points) write_point<D>(o, x);
  }
  o << "CELLS " << static_cast<std::int64_t>(mesh.cells.size()) << " " << static_cast<std::int64_t>(mesh.cells.size()) * (Cube<D>::corners + 1) << "\n";
  if (bin) {
    Bytes b, t;
    for (const auto& cell : mesh.cells) {
      append_big_endian<std::int32_t>(b, Cube<D>::corners);
      for (int v = 0; v < Cube<D>::corners; ++v) append_big_endian<std::int32_t>(b, cell[perm[v]]);
      append_big_endian<std::int32_t>(t, vtk_cell_type<D>());
    }
    block(b);
    o << "CELL_TYPES " << static_cast<std::int64_t>(mesh.cells.size()) << "\n";
    block(t);
  } else {
    for (const auto& cell : mesh.cells) {
      o << Cube<D>::corners;
      for (int v = 0; v < Cube<D>::corners; ++v) o << " " << cell[perm[v]];
      o << "\n";
    }
    o << "CELL_TYPES " << static_cast<std::int64_t>(mesh.cells.size()) << "\n";
    for (std::size_t e = 0; e < mesh.cells.size(); ++e) o << vtk_cell_type<D>() << "\n";
  }
  if (!f.empty()) o << "CELL_DATA " << static_cast<std::int64_t>(mesh.cells.size()) << "\n";
  for (const CellField& a : f) {
    o << "SCALARS " << a.name << " " << (a.integer ? (bin ? "int" : "long") : "double") << " 1\nLOOKUP_TABLE default\n";
    if (bin) {
      Bytes b;
      for (double v : a.values) {
        if (a.integer) append_big_endian<std::int32_t>(b, static_cast<std::int32_t>(v));
        else append_big_endian<double>(b, detail::finite_value(v));
      }
      block(b);
    } else {
      for (double v : a.values) detail::write_value(o, a, v);
    }
  }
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

}  // namespace pillow::io
