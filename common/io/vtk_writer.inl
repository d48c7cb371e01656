#pragma once
/// @file vtk_writer.inl
/// Bodies of vtk_writer.hpp: VTK legacy and XML documents.

#include <cmath>
#include <sstream>

#include "../quality/element_quality.hpp"
#include "vtk_writer.hpp"

namespace pillow::io {

namespace detail {
/// Infinite values (the condition number of an inverted element) are written
/// as +-1e30, Verdict's VERDICT_DBL_MAX convention, so that every reader
/// parses them.
inline double finite_value(double v) { return std::isinf(v) ? (v > 0 ? 1e30 : -1e30) : v; }

inline void write_value(std::ostream& o, const CellField& f, double v) {
  if (f.integer)
    o << static_cast<std::int64_t>(v);
  else
    o << finite_value(v);
  o << "\n";
}

/// The binary `.vtu` arrays, zlib-compressed in blocks (ZlibBlockWriter),
/// gathered before the XML is written: each array's offset into the
/// appended data must be known when its DataArray element is.
struct AppendedArrays {
  std::vector<Bytes> arrays;
  std::uint64_t offset = 0;  ///< of the next array

  template <class Fill>
  std::uint64_t add(Fill&& fill) {
    ZlibBlockWriter w;
    fill(w);
    arrays.push_back(w.finish());
    const std::uint64_t at = offset;
    offset += arrays.back().size();
    return at;
  }
  void write(std::ostream& o) const {
    o << "<AppendedData encoding=\"raw\">\n_";
    for (const Bytes& b : arrays) o.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    o << "\n</AppendedData>\n";
  }
};
}  // namespace detail

template <int D>
CellFields cell_fields(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  CellFields f{
      {"original_cell", true, {}}, {"in_urz", true, {}}, {"created_pass", true, {}}, {"scaled_jacobian", false, {}}};
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    f[0].values.push_back(static_cast<double>(mesh.info(e).cell));
    f[1].values.push_back(urz.contains(mesh.info(e).cell) ? 1 : 0);
    f[2].values.push_back(mesh.info(e).created_pass);
    f[3].values.push_back(element_scaled_jacobian(mesh, e));
  }
  return f;
}

template <int D>
void write_vtu(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc == Encoding::Binary;
  const auto np = static_cast<std::uint64_t>(mesh.points.size()), ne = static_cast<std::uint64_t>(mesh.cells.size());
  // Binary: every array compressed first (their offsets go into the XML), appended raw after it.
  detail::AppendedArrays appended;
  std::vector<std::uint64_t> at;
  if (bin) {
    at.push_back(appended.add([&](ZlibBlockWriter& b) {
      for (const Point<D>& x : mesh.points)
        for (int d = 0; d < 3; ++d) b.put_little_endian<double>(d < D ? x[d] : 0.0);
    }));
    at.push_back(appended.add([&](ZlibBlockWriter& b) {
      for (const auto& cell : mesh.cells)
        for (int v = 0; v < Cube<D>::corners; ++v) b.put_little_endian<std::int64_t>(cell[perm[v]]);
    }));
    at.push_back(appended.add([&](ZlibBlockWriter& b) {
      for (std::uint64_t e = 0; e < ne; ++e)
        b.put_little_endian<std::int64_t>(static_cast<std::int64_t>(e + 1) * Cube<D>::corners);
    }));
    at.push_back(appended.add([&](ZlibBlockWriter& b) {
      for (std::uint64_t e = 0; e < ne; ++e)
        b.put_little_endian<std::uint8_t>(static_cast<std::uint8_t>(vtk_cell_type<D>()));
    }));
    for (const CellField& a : f)
      at.push_back(appended.add([&](ZlibBlockWriter& b) {
        for (double v : a.values) {
          if (a.integer)
            b.put_little_endian<std::int64_t>(static_cast<std::int64_t>(v));
          else
            b.put_little_endian<double>(detail::finite_value(v));
        }
      }));
  }
  std::size_t next = 0;
  // The attributes that say where an array's values are: inline text, or an offset into the appended data.
  auto format = [&]() -> std::string {
    return bin ? "format=\"appended\" offset=\"" + std::to_string(at[next++]) + "\"" : "format=\"ascii\"";
  };
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\""
    << (bin ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << ne << "\">\n";
  o << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" " << format() << ">\n";
  if (!bin)
    for (const Point<D>& x : mesh.points) write_point<D>(o, x);
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" " << format() << ">\n";
  if (!bin)
    for (const auto& cell : mesh.cells) {
      for (int v = 0; v < Cube<D>::corners; ++v) o << (v ? " " : "") << cell[perm[v]];
      o << "\n";
    }
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" " << format() << ">\n";
  if (!bin)
    for (std::uint64_t e = 0; e < ne; ++e) o << (e + 1) * Cube<D>::corners << "\n";
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" " << format() << ">\n";
  if (!bin)
    for (std::uint64_t e = 0; e < ne; ++e) o << vtk_cell_type<D>() << "\n";
  o << "</DataArray>\n</Cells>\n<CellData" << (f.empty() ? "" : " Scalars=\"" + f.back().name + "\"") << ">\n";
  for (const CellField& a : f) {
    o << "<DataArray type=\"" << (a.integer ? "Int64" : "Float64") << "\" Name=\"" << a.name << "\" " << format()
      << ">\n";
    if (!bin)
      for (double v : a.values) detail::write_value(o, a, v);
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  if (bin) appended.write(o);
  o << "</VTKFile>\n";
}

template <int D>
void write_legacy_vtk(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc == Encoding::Binary;
  const auto np = static_cast<std::int64_t>(mesh.points.size()), ne = static_cast<std::int64_t>(mesh.cells.size());
  o << "# vtk DataFile Version 4.2\npillowref two-refinement by pillowing\n"
    << (bin ? "BINARY" : "ASCII") << "\nDATASET UNSTRUCTURED_GRID\n";
  o << "POINTS " << np << " double\n";
  if (bin) {
    for (const Point<D>& x : mesh.points)
      for (int d = 0; d < 3; ++d) write_big_endian<double>(o, d < D ? x[d] : 0.0);
    o << "\n";
  } else {
    for (const Point<D>& x : mesh.points) write_point<D>(o, x);
  }
  o << "CELLS " << ne << " " << ne * (Cube<D>::corners + 1) << "\n";
  if (bin) {
    for (const auto& cell : mesh.cells) {
      write_big_endian<std::int32_t>(o, Cube<D>::corners);
      for (int v = 0; v < Cube<D>::corners; ++v) write_big_endian<std::int32_t>(o, cell[perm[v]]);
    }
    o << "\nCELL_TYPES " << ne << "\n";
    for (std::int64_t e = 0; e < ne; ++e) write_big_endian<std::int32_t>(o, vtk_cell_type<D>());
    o << "\n";
  } else {
    for (const auto& cell : mesh.cells) {
      o << Cube<D>::corners;
      for (int v = 0; v < Cube<D>::corners; ++v) o << " " << cell[perm[v]];
      o << "\n";
    }
    o << "CELL_TYPES " << ne << "\n";
    for (std::int64_t e = 0; e < ne; ++e) o << vtk_cell_type<D>() << "\n";
  }
  if (!f.empty()) o << "CELL_DATA " << ne << "\n";
  for (const CellField& a : f) {
    o << "SCALARS " << a.name << " " << (a.integer ? (bin ? "int" : "long") : "double") << " 1\nLOOKUP_TABLE default\n";
    if (bin) {
      for (double v : a.values) {
        if (a.integer)
          write_big_endian<std::int32_t>(o, static_cast<std::int32_t>(v));
        else
          write_big_endian<double>(o, detail::finite_value(v));
      }
      o << "\n";
    } else {
      for (double v : a.values) detail::write_value(o, a, v);
    }
  }
}

}  // namespace pillow::io
