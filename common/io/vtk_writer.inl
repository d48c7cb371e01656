#pragma once
/// @file vtk_writer.inl
/// Bodies of vtk_writer.hpp: VTK legacy and XML documents.

#include <algorithm>
#include <cmath>
#include <limits>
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

/// One array of a binary `.vtu` file: its VTK type, the bytes of one value
/// and the number of values.
struct VtuArray {
  std::string type;
  int size = 0;
  std::uint64_t count = 0;
  std::uint64_t bytes() const { return count * static_cast<std::uint64_t>(size); }
};

inline bool fits_int32(double v) {
  return v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max();
}

/// The arrays of a binary `.vtu` file in document order: Points,
/// connectivity, offsets, types, then the cell fields. Node ids, offsets and
/// integer fields are Int32 where every value fits (the file is then about
/// half the size), Int64 otherwise.
template <int D>
std::vector<VtuArray> vtu_binary_arrays(const MeshArrays<D>& mesh, const CellFields& f) {
  const auto np = static_cast<std::uint64_t>(mesh.points.size()), ne = static_cast<std::uint64_t>(mesh.cells.size());
  constexpr auto corners = static_cast<std::uint64_t>(Cube<D>::corners);
  auto integers = [](bool fit) { return fit ? VtuArray{"Int32", 4, 0} : VtuArray{"Int64", 8, 0}; };
  std::vector<VtuArray> a{{"Float64", 8, 3 * np},
                          integers(np <= std::numeric_limits<std::int32_t>::max()),
                          integers(ne * corners <= std::numeric_limits<std::int32_t>::max()),
                          {"UInt8", 1, ne}};
  a[1].count = ne * corners;
  a[2].count = ne;
  for (const CellField& c : f) {
    VtuArray v =
        c.integer ? integers(std::all_of(c.values.begin(), c.values.end(), fits_int32)) : VtuArray{"Float64", 8, 0};
    v.count = c.values.size();
    a.push_back(v);
  }
  return a;
}

/// Put integer `v` as an Int32 or Int64 value, as `a` says.
template <class Writer>
void put_integer(Writer& w, const VtuArray& a, std::int64_t v) {
  if (a.size == 4)
    w.put_little_endian(static_cast<std::int32_t>(v));
  else
    w.put_little_endian(v);
}

/// Put the values of array `k` of vtu_binary_arrays() into `w` (a
/// ZlibBlockWriter or a RawArrayWriter), in the type it names.
template <int D, class Writer>
void put_vtu_array(Writer& w, std::size_t k, const std::vector<VtuArray>& arrays, const MeshArrays<D>& mesh,
                   const CellFields& f) {
  const VtuArray& a = arrays[k];
  switch (k) {
    case 0:
      for (const Point<D>& x : mesh.points)
        for (int d = 0; d < 3; ++d) w.put_little_endian(d < D ? x[d] : 0.0);
      return;
    case 1: {
      const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
      for (const auto& cell : mesh.cells)
        for (int v = 0; v < Cube<D>::corners; ++v) put_integer(w, a, static_cast<std::int64_t>(cell[perm[v]]));
      return;
    }
    case 2:
      for (std::uint64_t e = 0; e < a.count; ++e)
        put_integer(w, a, static_cast<std::int64_t>(e + 1) * Cube<D>::corners);
      return;
    case 3:
      for (std::uint64_t e = 0; e < a.count; ++e) w.put_little_endian(static_cast<std::uint8_t>(vtk_cell_type<D>()));
      return;
    default:
      for (double v : f[k - 4].values) {
        if (f[k - 4].integer)
          put_integer(w, a, static_cast<std::int64_t>(v));
        else
          w.put_little_endian(finite_value(v));
      }
  }
}
}  // namespace detail

namespace detail {

/// cell_fields() of `count` elements, each given by its ElementInfo (info(e)) and its corner points (corners(e)).
template <int D, class Info, class Corners>
CellFields cell_fields_of(std::int64_t count, const UniformRefinementZone<D>& urz, Info&& info, Corners&& corners) {
  CellFields f{
      {"original_cell", true, {}}, {"in_urz", true, {}}, {"created_pass", true, {}}, {"scaled_jacobian", false, {}}};
  for (CellField& field : f) field.values.reserve(static_cast<std::size_t>(count));
  for (std::int64_t e = 0; e < count; ++e) {
    const ElementInfo& i = info(e);
    f[0].values.push_back(static_cast<double>(i.cell));
    f[1].values.push_back(urz.contains(i.cell) ? 1 : 0);
    f[2].values.push_back(i.created_pass);
    f[3].values.push_back(scaled_jacobian<D>(corners(e)));
  }
  return f;
}

}  // namespace detail

template <int D>
CellFields cell_fields(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  return detail::cell_fields_of<D>(
      mesh.element_count(), urz,
      [&](std::int64_t e) -> const ElementInfo& { return mesh.info(static_cast<ElementId>(e)); },
      [&](std::int64_t e) { return corner_points(mesh, static_cast<ElementId>(e)); });
}

template <int D>
CellFields cell_fields(const WholeMesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  return detail::cell_fields_of<D>(
      static_cast<std::int64_t>(mesh.elements.size()), urz,
      [&](std::int64_t e) -> const ElementInfo& { return mesh.infos[static_cast<std::size_t>(e)]; },
      [&](std::int64_t e) {
        CornerPoints<D> x;
        const auto& v = mesh.elements[static_cast<std::size_t>(e)];
        for (int c = 0; c < Cube<D>::corners; ++c) x[c] = mesh.points[static_cast<std::size_t>(v[c])];
        return x;
      });
}

template <int D>
void write_vtu(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc != Encoding::Ascii, zlib = enc == Encoding::Zlib;
  const auto np = static_cast<std::uint64_t>(mesh.points.size()), ne = static_cast<std::uint64_t>(mesh.cells.size());
  // Binary: each array's offset into the appended data goes into its DataArray element, so the sizes come
  // first: computed for raw data, by compressing every array first for zlib.
  const std::vector<detail::VtuArray> arrays =
      bin ? detail::vtu_binary_arrays<D>(mesh, f) : std::vector<detail::VtuArray>{};
  std::vector<Bytes> compressed;
  std::vector<std::uint64_t> at;
  std::uint64_t offset = 0;
  for (std::size_t k = 0; k < arrays.size(); ++k) {
    at.push_back(offset);
    if (zlib) {
      ZlibBlockWriter w;
      detail::put_vtu_array<D>(w, k, arrays, mesh, f);
      compressed.push_back(w.finish());
      offset += compressed.back().size();
    } else {
      offset += 8 + arrays[k].bytes();
    }
  }
  std::size_t next = 0;
  // Array `next`'s type, and where its values are (inline text or an offset into the appended data).
  auto type = [&](const char* ascii_type) -> std::string { return bin ? arrays[next].type : ascii_type; };
  auto format = [&]() -> std::string {
    if (!bin) return "format=\"ascii\"";
    return "format=\"appended\" offset=\"" + std::to_string(at[next++]) + "\"";
  };
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\""
    << (zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << ne << "\">\n";
  o << "<Points>\n<DataArray type=\"" << type("Float64") << "\" NumberOfComponents=\"3\" " << format() << ">\n";
  if (!bin)
    for (const Point<D>& x : mesh.points) write_point<D>(o, x);
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"" << type("Int64") << "\" Name=\"connectivity\" "
    << format() << ">\n";
  if (!bin)
    for (const auto& cell : mesh.cells) {
      for (int v = 0; v < Cube<D>::corners; ++v) o << (v ? " " : "") << cell[perm[v]];
      o << "\n";
    }
  o << "</DataArray>\n<DataArray type=\"" << type("Int64") << "\" Name=\"offsets\" " << format() << ">\n";
  if (!bin)
    for (std::uint64_t e = 0; e < ne; ++e) o << (e + 1) * Cube<D>::corners << "\n";
  o << "</DataArray>\n<DataArray type=\"" << type("UInt8") << "\" Name=\"types\" " << format() << ">\n";
  if (!bin)
    for (std::uint64_t e = 0; e < ne; ++e) o << vtk_cell_type<D>() << "\n";
  o << "</DataArray>\n</Cells>\n<CellData" << (f.empty() ? "" : " Scalars=\"" + f.back().name + "\"") << ">\n";
  for (const CellField& a : f) {
    o << "<DataArray type=\"" << type(a.integer ? "Int64" : "Float64") << "\" Name=\"" << a.name << "\" " << format()
      << ">\n";
    if (!bin)
      for (double v : a.values) detail::write_value(o, a, v);
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  if (bin) {
    o << "<AppendedData encoding=\"raw\">\n_";
    for (std::size_t k = 0; k < arrays.size(); ++k)
      if (zlib) {
        o.write(reinterpret_cast<const char*>(compressed[k].data()),
                static_cast<std::streamsize>(compressed[k].size()));
      } else {
        RawArrayWriter w(o, arrays[k].bytes());
        detail::put_vtu_array<D>(w, k, arrays, mesh, f);
        w.finish();
      }
    o << "\n</AppendedData>\n";
  }
  o << "</VTKFile>\n";
}

template <int D>
void write_legacy_vtk(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  const bool bin = enc != Encoding::Ascii;  // legacy VTK has no compression: Zlib is Binary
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
