#pragma once
/// @file vtk_reader.hpp
/// Reading quad and hex meshes from VTK files (VTK file formats: legacy
/// "simple legacy format" DATASET UNSTRUCTURED_GRID, and XML UnstructuredGrid
/// .vtu), ASCII data. Cells are converted to the internal Cube<D> order
/// through vertex_order.hpp. Every error names the file and, where there is
/// one, the line or the cell.

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <type_traits>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../cube.hpp"
#include "../structured_grid.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// An unstructured quad (D = 2) or hex (D = 3) mesh as read.
struct ReadMesh {
  int dimension = 0;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::int64_t>> cells;  ///< internal Cube<D> order
  std::map<std::string, std::vector<double>> cell_data;  ///< one-component cell arrays, by name
};

namespace detail {

[[noreturn]] inline void read_error(const std::string& file, const std::string& what) { throw std::runtime_error(file + ": " + what); }

/// Check the cell types and node ids, and convert VTK order to internal.
inline ReadMesh finish_read(const std::string& file, std::vector<Eigen::Vector3d> points, const std::vector<std::vector<std::int64_t>>& vtk_cells,
                            const std::vector<int>& types) {
  ReadMesh m;
  m.points = std::move(points);
  if (vtk_cells.size() != types.size()) read_error(file, std::to_string(vtk_cells.size()) + " cells but " + std::to_string(types.size()) + " cell types");
  if (vtk_cells.empty()) read_error(file, "the mesh has no cells");
  for (std::size_t e = 0; e < vtk_cells.size(); ++e) {
    const int t = types[e];
    const int dim = t == vtk_cell_type<2>() ? 2 : t == vtk_cell_type<3>() ? 3 : 0;
    if (!dim) read_error(file, "cell " + std::to_string(e) + " has VTK type " + std::to_string(t) + "; only quads (9) and hexes (12) are read");
    if (m.dimension && dim != m.dimension) read_error(file, "cell " + std::to_string(e) + " mixes quads and hexes");
    m.dimension = dim;
    const std::size_t corners = std::size_t{1} << dim;
    if (vtk_cells[e].size() != corners)
      read_error(file, "cell " + std::to_string(e) + " has " + std::to_string(vtk_cells[e].size()) + " nodes, its type needs " + std::to_string(corners));
    for (std::int64_t n : vtk_cells[e])
      if (n < 0 || n >= static_cast<std::int64_t>(m.points.size()))
        read_error(file, "cell " + std::to_string(e) + " refers to node " + std::to_string(n) + ", outside 0.." + std::to_string(m.points.size() - 1));
    std::vector<std::int64_t> internal(corners);
    for (std::size_t v = 0; v < corners; ++v) {
      const int c = dim == 2 ? vtk_from_internal<2>()[v] : vtk_from_internal<3>()[v];
      internal[static_cast<std::size_t>(c)] = vtk_cells[e][v];
    }
    m.cells.push_back(std::move(internal));
  }
  if (m.dimension == 2)
    for (std::size_t n = 0; n < m.points.size(); ++n)
      if (m.points[n].z() != 0) read_error(file, "node " + std::to_string(n) + " of a quad mesh is off the plane z = 0");
  return m;
}

/// Whitespace-separated tokens with the line each starts on.
struct Tokens {
  std::string file;
  std::vector<std::pair<std::string, int>> items;
  std::size_t at = 0;
  bool done() const { return at >= items.size(); }
  std::size_t left() const { return items.size() - at; }
  const std::string& peek() const { return items[at].first; }
  int line() const { return done() ? (items.empty() ? 0 : items.back().second) : items[at].second; }
  std::string next(const std::string& what) {
    if (done()) read_error(file, "ends before " + what);
    return items[at++].first;
  }
  template <class T>
  T number(const std::string& what) {
    const int l = line();
    const std::string s = next(what);
    std::istringstream in(s);
    T v{};
    if constexpr (std::is_floating_point_v<T>) {
      char* end = nullptr;
      v = static_cast<T>(std::strtod(s.c_str(), &end));  // also reads inf and nan
      if (end != s.c_str() + s.size() || s.empty()) read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found '" + s + "'");
      return v;
    }
    in >> v;
    if (in.fail() || !in.eof()) read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found '" + s + "'");
    return v;
  }
};

inline Tokens tokenize(const std::string& file, const std::string& text, int first_line = 1) {
  Tokens t;
  t.file = file;
  int line = first_line;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '\n') ++line;
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const std::size_t j = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    t.items.emplace_back(text.substr(j, i - j), line);
  }
  return t;
}

inline std::string read_all(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) read_error(file, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline ReadMesh read_legacy_vtk(const std::string& file, const std::string& text) {
  // Header: version line, title line, ASCII|BINARY, then DATASET.
  std::istringstream in(text);
  std::string version, title, format;
  std::getline(in, version);
  std::getline(in, title);
  std::getline(in, format);
  if (version.rfind("# vtk DataFile", 0) != 0) read_error(file, "line 1: not a legacy VTK file (no '# vtk DataFile' header)");
  if (format.find("ASCII") == std::string::npos) read_error(file, "line 3: only ASCII legacy files are read (found '" + format + "')");
  if (!in) read_error(file, "ends after its header");
  const std::size_t body = static_cast<std::size_t>(in.tellg());
  Tokens t = tokenize(file, text.substr(body), 4);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::int64_t>> cells;
  std::vector<int> types;
  std::map<std::string, std::vector<double>> cell_data;
  bool grid = false;
  while (!t.done()) {
    const int l = t.line();
    const std::string key = t.next("a section");
    if (key == "DATASET") {
      if (t.next("the dataset type") != "UNSTRUCTURED_GRID") read_error(file, "line " + std::to_string(l) + ": only DATASET UNSTRUCTURED_GRID is read");
      grid = true;
    } else if (key == "POINTS") {
      const auto n = t.number<std::int64_t>("the number of points");
      t.next("the point type");
      if (n < 0 || static_cast<std::size_t>(n) > t.left() / 3) read_error(file, "line " + std::to_string(l) + ": " + std::to_string(n) + " points announced, the file is shorter");
      points.resize(static_cast<std::size_t>(n));
      for (auto& p : points)
        for (int d = 0; d < 3; ++d) p[d] = t.number<double>("a point coordinate");
    } else if (key == "CELLS") {
      const auto n = t.number<std::int64_t>("the number of cells");
      t.number<std::int64_t>("the size of the cell list");
      if (n < 0 || static_cast<std::size_t>(n) > t.left()) read_error(file, "line " + std::to_string(l) + ": " + std::to_string(n) + " cells announced, the file is shorter");
      cells.resize(static_cast<std::size_t>(n));
      for (auto& c : cells) {
        const auto k = t.number<std::int64_t>("a cell's node count");
        if (k < 0 || k > 64) read_error(file, "line " + std::to_string(t.line()) + ": a cell with " + std::to_string(k) + " nodes");
        for (std::int64_t j = 0; j < k; ++j) c.push_back(t.number<std::int64_t>("a node id"));
      }
    } else if (key == "CELL_TYPES") {
      const auto n = t.number<std::int64_t>("the number of cell types");
      if (n < 0 || static_cast<std::size_t>(n) > t.left()) read_error(file, "line " + std::to_string(l) + ": " + std::to_string(n) + " cell types announced, the file is shorter");
      for (std::int64_t j = 0; j < n; ++j) types.push_back(t.number<int>("a cell type"));
    } else if (key == "CELL_DATA") {
      const auto n = t.number<std::int64_t>("the number of cell values");
      if (n != static_cast<std::int64_t>(cells.size()))
        read_error(file, "line " + std::to_string(l) + ": CELL_DATA " + std::to_string(n) + " for " + std::to_string(cells.size()) + " cells");
      // SCALARS name type [1] / LOOKUP_TABLE name / n values; anything else ends the cell data.
      while (!t.done() && t.peek() == "SCALARS") {
        t.next("SCALARS");
        const std::string name = t.next("the array name");
        t.next("the array type");
        if (!t.done() && t.peek() == "1") t.next("the component count");
        if (t.next("LOOKUP_TABLE") != "LOOKUP_TABLE") read_error(file, "line " + std::to_string(t.line()) + ": SCALARS " + name + " without LOOKUP_TABLE");
        t.next("the lookup table name");
        std::vector<double>& values = cell_data[name];
        for (std::int64_t j = 0; j < n; ++j) values.push_back(t.number<double>("a value of " + name));
      }
      break;
    } else if (key == "POINT_DATA") {
      break;  // point data is not needed
    } else {
      read_error(file, "line " + std::to_string(l) + ": unexpected '" + key + "'");
    }
  }
  if (!grid) read_error(file, "no DATASET UNSTRUCTURED_GRID");
  ReadMesh m = finish_read(file, std::move(points), cells, types);
  m.cell_data = std::move(cell_data);
  return m;
}

/// The text of the first <DataArray ...>...</DataArray> after `from` whose
/// Name is `name` (or, with name empty, the first), with its start line.
inline std::pair<std::string, int> vtu_array(const std::string& file, const std::string& text, std::size_t from, const std::string& name) {
  std::size_t at = from;
  while ((at = text.find("<DataArray", at)) != std::string::npos) {
    const std::size_t close = text.find('>', at);
    if (close == std::string::npos) break;
    const std::string tag = text.substr(at, close - at);
    const bool named = name.empty() || tag.find("Name=\"" + name + "\"") != std::string::npos;
    if (named) {
      if (tag.find("format=\"ascii\"") == std::string::npos)
        read_error(file, "DataArray " + (name.empty() ? std::string("of the points") : name) + ": only format=\"ascii\" is read");
      const std::size_t end = text.find("</DataArray>", close);
      if (end == std::string::npos) read_error(file, "DataArray " + name + " is not closed");
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(close), '\n'));
      return {text.substr(close + 1, end - close - 1), line};
    }
    at = close;
  }
  read_error(file, "no DataArray " + (name.empty() ? std::string("in <Points>") : "named " + name));
}

inline ReadMesh read_vtu(const std::string& file, const std::string& text) {
  if (text.find("<VTKFile") == std::string::npos || text.find("UnstructuredGrid") == std::string::npos)
    read_error(file, "not a VTK XML UnstructuredGrid file");
  if (text.find("<AppendedData") != std::string::npos) read_error(file, "appended data is not read; write the file with ascii DataArrays");
  const std::size_t pts = text.find("<Points>");
  if (pts == std::string::npos) read_error(file, "no <Points>");
  auto [ptext, pline] = vtu_array(file, text, pts, "");
  Tokens pt = tokenize(file, ptext, pline);
  std::vector<Eigen::Vector3d> points;
  while (!pt.done()) {
    Eigen::Vector3d p;
    for (int d = 0; d < 3; ++d) p[d] = pt.number<double>("a point coordinate");
    points.push_back(p);
  }
  const std::size_t cells_at = text.find("<Cells>");
  if (cells_at == std::string::npos) read_error(file, "no <Cells>");
  auto [ctext, cline] = vtu_array(file, text, cells_at, "connectivity");
  auto [otext, oline] = vtu_array(file, text, cells_at, "offsets");
  auto [ttext, tline] = vtu_array(file, text, cells_at, "types");
  Tokens ct = tokenize(file, ctext, cline), ot = tokenize(file, otext, oline), tt = tokenize(file, ttext, tline);
  std::vector<std::int64_t> connectivity;
  while (!ct.done()) connectivity.push_back(ct.number<std::int64_t>("a node id"));
  std::vector<std::vector<std::int64_t>> cells;
  std::int64_t previous = 0;
  while (!ot.done()) {
    const int l = ot.line();
    const auto off = ot.number<std::int64_t>("an offset");
    if (off < previous || off > static_cast<std::int64_t>(connectivity.size()))
      read_error(file, "line " + std::to_string(l) + ": offset " + std::to_string(off) + " out of order or past the connectivity");
    cells.emplace_back(connectivity.begin() + previous, connectivity.begin() + off);
    previous = off;
  }
  std::vector<int> types;
  while (!tt.done()) types.push_back(tt.number<int>("a cell type"));
  ReadMesh m = finish_read(file, std::move(points), cells, types);
  // <CellData>: every ascii DataArray with a Name.
  const std::size_t cd = text.find("<CellData");
  const std::size_t cd_end = cd == std::string::npos ? cd : text.find("</CellData>", cd);
  for (std::size_t at = cd; cd != std::string::npos && (at = text.find("<DataArray", at)) != std::string::npos && at < cd_end;) {
    const std::size_t start = at, close = text.find('>', at);
    if (close == std::string::npos) break;
    const std::string tag = text.substr(start, close - start);
    const std::size_t n0 = tag.find("Name=\"");
    at = close;
    if (n0 == std::string::npos || tag.find("format=\"ascii\"") == std::string::npos) continue;
    const std::string name = tag.substr(n0 + 6, tag.find('"', n0 + 6) - n0 - 6);
    auto [vtext, vline] = vtu_array(file, text, start, name);
    Tokens vt = tokenize(file, vtext, vline);
    std::vector<double>& values = m.cell_data[name];
    while (!vt.done()) values.push_back(vt.number<double>("a value of " + name));
  }
  for (const auto& [name, values] : m.cell_data)
    if (values.size() != m.cells.size())
      read_error(file, "cell array " + name + " has " + std::to_string(values.size()) + " values for " + std::to_string(m.cells.size()) + " cells");
  return m;
}

}  // namespace detail

/// Read a quad or hex mesh by extension: ".vtk" (legacy) or ".vtu" (XML).
/// @throws std::runtime_error with a one-line message naming the file.
inline ReadMesh read_mesh(const std::string& file) {
  auto ends = [&](const std::string& s) { return file.size() >= s.size() && file.compare(file.size() - s.size(), s.size(), s) == 0; };
  if (!ends(".vtk") && !ends(".vtu")) detail::read_error(file, "unknown mesh format (read: .vtk, .vtu)");
  const std::string text = detail::read_all(file);
  return ends(".vtk") ? detail::read_legacy_vtk(file, text) : detail::read_vtu(file, text);
}

}  // namespace pillow::io
