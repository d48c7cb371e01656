/// @file vtk_legacy_reader.cpp
/// Reading legacy VTK files ("simple legacy format", VTK User's Guide, "VTK
/// File Formats"): DATASET UNSTRUCTURED_GRID, ASCII or BINARY (binary data
/// big-endian, each block followed by a newline), the cell layout of
/// versions up to 4.2 (CELLS n size: a count before each cell's ids) and of
/// version 5.1 (CELLS with OFFSETS and CONNECTIVITY arrays), SCALARS and
/// FIELD cell arrays with one component, and the METADATA blocks VTK 9
/// writes. Errors name the file and the line (ASCII) or section (binary).

#include "vtk_legacy_reader.hpp"

#include <map>
#include <string>
#include <vector>

#include "parse_number.hpp"
#include "printable.hpp"
#include "read_mesh.hpp"
#include "vtk_types.hpp"

namespace pillow::io {

namespace {

/// A cursor over a legacy file: words and lines in ASCII parts, raw blocks in binary ones.
class LegacyCursor {
 public:
  LegacyCursor(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  bool binary = false;
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  int line() const { return line_; }
  [[noreturn]] void fail(const std::string& what) const {
    read_error(file_, "line " + std::to_string(line_) + ": " + what);
  }

  /// The rest of the current line (without its newline), consumed.
  std::string line_text() {
    const std::size_t e = text_.find('\n', pos_);
    std::string s = text_.substr(pos_, e == std::string::npos ? std::string::npos : e - pos_);
    pos_ = e == std::string::npos ? text_.size() : e + 1;
    ++line_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  std::string word(const std::string& what) {
    skip_space();
    if (pos_ >= text_.size()) read_error(file_, "ends before " + what);
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  /// a * b for two counts, or an error when the product cannot be in the file.
  std::size_t product(std::size_t a, std::size_t b, const std::string& what) {
    if (b && a > (text_.size() + 1) / b)
      fail(what + ": " + std::to_string(a) + " x " + std::to_string(b) + " values announced, the file is shorter");
    return a * b;
  }
  std::int64_t integer(const std::string& what) {
    const std::string s = word(what);
    const auto v = parse_int64(s);
    if (!v) fail("expected " + what + ", found " + excerpt(s));
    return *v;
  }
  /// True when the next word starts with a digit (an optional count).
  bool peek_is_number() {
    skip_space();
    return pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]));
  }
  /// A count announced by the file, bounded by the bytes left (each value takes at least `min_bytes`).
  std::size_t count(const std::string& what, std::size_t min_bytes) {
    const std::int64_t n = integer(what);
    if (n < 0 || static_cast<std::size_t>(n) > (text_.size() - pos_) / min_bytes)
      fail(std::to_string(n) + " " + what + " announced, the file is shorter");
    return static_cast<std::size_t>(n);
  }
  /// n values of the named legacy type: ASCII words, or a big-endian block
  /// starting after the current line's newline.
  std::vector<double> values(std::size_t n, const std::string& type, const std::string& what) {
    const auto t = vtk_legacy_type(type);
    if (!t) fail("data type '" + type + "' of " + what + " is not read");
    if (!binary) {
      if (n > (text_.size() - pos_ + 1) / 2)
        fail(std::to_string(n) + " values of " + what +
             " announced, the file is shorter");  // each takes a digit and a space
      std::vector<double> v(n);
      for (std::size_t k = 0; k < n; ++k) {
        const std::string s = word("the values of " + what);
        const auto value = parse_double(s);
        if (!value) fail("expected a value of " + what + ", found " + excerpt(s));
        v[k] = *value;
      }
      return v;
    }
    const std::size_t e = text_.find('\n', pos_);  // the data start after the header line
    if (e == std::string::npos) read_error(file_, what + ": no binary data after its header line");
    pos_ = e + 1;
    try {
      std::vector<double> v =
          decode_numbers(reinterpret_cast<const unsigned char*>(text_.data()) + pos_, text_.size() - pos_, n, *t, true);
      pos_ += n * static_cast<std::size_t>(t->size);
      return v;
    } catch (const std::invalid_argument& ex) {
      read_error(file_, what + " (binary): " + ex.what());
    }
  }
  /// Skip a METADATA block: lines up to an empty one.
  void skip_metadata() {
    line_text();  // rest of the METADATA line
    while (pos_ < text_.size() && !line_text().empty()) {
    }
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string file_;
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

/// Attribute arrays after CELL_DATA or POINT_DATA: one-component SCALARS and
/// FIELD arrays go into `out` (n values each); the rest is read past.
/// @return false when an unknown keyword ends the attributes (it is left unread: caller decides).
bool read_legacy_attributes(LegacyCursor& c, std::size_t n, std::map<std::string, std::vector<double>>* out,
                            std::string& next) {
  while (!c.at_end()) {
    next = c.word("a section");
    if (next == "SCALARS") {
      const std::string name = c.word("the array name"), type = c.word("the array type");
      std::size_t comps = 1;
      if (c.peek_is_number()) comps = std::max<std::size_t>(1, c.count("components", 1));
      if (c.word("LOOKUP_TABLE") != "LOOKUP_TABLE") c.fail("SCALARS " + name + " without LOOKUP_TABLE");
      c.word("the lookup table name");
      auto v = c.values(c.product(n, comps, "SCALARS " + name), type, "SCALARS " + name);
      if (out && comps == 1) (*out)[name] = std::move(v);
    } else if (next == "FIELD") {
      c.word("the field name");
      const std::size_t arrays = c.count("field arrays", 4);
      for (std::size_t a = 0; a < arrays; ++a) {
        const std::string name = c.word("a field array name");
        if (name == "METADATA") {  // VTK 9 may write metadata between field arrays
          c.skip_metadata();
          --a;
          continue;
        }
        const std::size_t comps = c.count("components", 1), tuples = c.count("tuples", 1);
        const std::string type = c.word("the array type");
        auto v = c.values(c.product(comps, tuples, "FIELD array " + name), type, "FIELD array " + name);
        if (out && comps == 1 && tuples == n) (*out)[name] = std::move(v);
      }
    } else if (next == "VECTORS" || next == "NORMALS" || next == "TENSORS") {
      const std::string name = c.word("the array name"), type = c.word("the array type");
      c.values(c.product(n, next == "TENSORS" ? 9 : 3, next), type, next + " " + name);
    } else if (next == "TEXTURE_COORDINATES") {
      const std::string name = c.word("the array name");
      const std::size_t dim = c.count("texture dimensions", 1);
      c.values(c.product(n, dim, next), c.word("the array type"), next + " " + name);
    } else if (next == "GLOBAL_IDS" || next == "PEDIGREE_IDS") {
      const std::string name = c.word("the array name");
      c.values(n, c.word("the array type"), next + " " + name);
    } else if (next == "COLOR_SCALARS") {
      const std::string name = c.word("the array name");
      const std::size_t comps = c.count("colour components", 1);
      c.values(c.product(n, comps, next), c.binary ? "unsigned_char" : "float", next + " " + name);
    } else if (next == "LOOKUP_TABLE") {
      const std::string name = c.word("the table name");
      const std::size_t size = c.count("table entries", 4);
      c.values(c.product(size, 4, next), c.binary ? "unsigned_char" : "float", next + " " + name);
    } else if (next == "METADATA") {
      c.skip_metadata();
    } else {
      return false;
    }
  }
  next.clear();
  return true;
}

}  // namespace

/// Read a legacy VTK unstructured grid of quads or hexes.
/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_legacy_vtk(const std::string& file, const std::string& text) {
  LegacyCursor c(file, text);
  const std::string version = c.line_text();
  if (version.rfind("# vtk DataFile", 0) != 0)
    read_error(file, "line 1: not a legacy VTK file (no '# vtk DataFile' header)");
  const bool v5 = version.find("Version 5") != std::string::npos;
  if (c.at_end()) read_error(file, "ends after line 1");
  c.line_text();  // title
  if (c.at_end()) read_error(file, "ends after its title");
  const std::string format = c.word("ASCII or BINARY");
  if (format == "BINARY")
    c.binary = true;
  else if (format != "ASCII")
    c.fail("expected ASCII or BINARY, found " + excerpt(format));
  std::vector<Eigen::Vector3d> points;
  std::vector<FileCell> cells;
  std::vector<std::vector<std::int64_t>> connectivity;
  std::vector<int> types;
  std::map<std::string, std::vector<double>> cell_data;
  bool grid = false, single = false;
  std::string key;
  bool have_key = false;
  while (have_key || !c.at_end()) {
    if (!have_key) key = c.word("a section");
    have_key = false;
    if (key == "DATASET") {
      if (c.word("the dataset type") != "UNSTRUCTURED_GRID") c.fail("only DATASET UNSTRUCTURED_GRID is read");
      grid = true;
    } else if (key == "POINTS") {
      const std::size_t n = c.count("points", 3);
      const std::string type = c.word("the point type");
      single = type == "float";
      const auto v = c.values(3 * n, type, "POINTS");
      points.resize(n);
      for (std::size_t k = 0; k < n; ++k) points[k] = Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
    } else if (key == "CELLS" && !v5) {
      const std::size_t n = c.count("cells", 2), size = c.count("cell list entries", 1);
      const auto v = c.values(size, "int", "CELLS");
      std::size_t at = 0;
      for (std::size_t e = 0; e < n; ++e) {
        if (at >= v.size())
          c.fail("CELLS: the cell list ends at cell " + std::to_string(e) + " of " + std::to_string(n));
        const std::int64_t k =
            integer_value(v[at++], file, [&] { return "CELLS: the node count of cell " + std::to_string(e); });
        if (k < 0 || static_cast<std::size_t>(k) > v.size() - at)
          c.fail("CELLS: cell " + std::to_string(e) + " announces " + std::to_string(k) + " nodes, past the list");
        std::vector<std::int64_t> ids;
        for (std::size_t j = at; j < at + static_cast<std::size_t>(k); ++j)
          ids.push_back(integer_value(v[j], file, [&] { return "CELLS: a node of cell " + std::to_string(e); }));
        connectivity.push_back(std::move(ids));
        at += static_cast<std::size_t>(k);
      }
    } else if (key == "CELLS") {  // version 5.1: CELLS offsets connectivity, then the two arrays
      const std::size_t no = c.count("offsets", 1), nc = c.count("connectivity entries", 1);
      if (c.word("OFFSETS") != "OFFSETS") c.fail("CELLS without OFFSETS (version 5.1 layout)");
      const auto off = c.values(no, c.word("the offset type"), "OFFSETS");
      if (c.word("CONNECTIVITY") != "CONNECTIVITY") c.fail("OFFSETS without CONNECTIVITY");
      const auto con = c.values(nc, c.word("the connectivity type"), "CONNECTIVITY");
      for (std::size_t e = 0; e + 1 < off.size(); ++e) {
        const std::int64_t a = integer_value(off[e], file, "OFFSETS"), b = integer_value(off[e + 1], file, "OFFSETS");
        if (a < 0 || b < a || b > static_cast<std::int64_t>(con.size()))
          c.fail("OFFSETS: offsets of cell " + std::to_string(e) + " out of order or past CONNECTIVITY");
        std::vector<std::int64_t> ids;
        for (std::int64_t j = a; j < b; ++j)
          ids.push_back(integer_value(con[static_cast<std::size_t>(j)], file, "CONNECTIVITY"));
        connectivity.push_back(std::move(ids));
      }
    } else if (key == "CELL_TYPES") {
      const std::size_t n = c.count("cell types", 1);
      for (double t : c.values(n, "int", "CELL_TYPES"))
        types.push_back(static_cast<int>(std::clamp<std::int64_t>(integer_value(t, file, "CELL_TYPES"), -1, 1000)));
    } else if (key == "CELL_DATA" || key == "POINT_DATA") {
      const bool cell = key == "CELL_DATA";
      const std::size_t n = c.count(cell ? "cell values" : "point values", 1);
      if (cell && n != connectivity.size())
        c.fail("CELL_DATA " + std::to_string(n) + " for " + std::to_string(connectivity.size()) + " cells");
      if (!read_legacy_attributes(c, n, cell ? &cell_data : nullptr, key)) have_key = true;
    } else if (key == "FIELD") {  // dataset-level field data (e.g. TimeValue): read past
      have_key = false;
      std::string next;
      c.word("the field name");
      const std::size_t arrays = c.count("field arrays", 4);
      for (std::size_t a = 0; a < arrays; ++a) {
        const std::string name = c.word("a field array name");
        const std::size_t comps = c.count("components", 1), tuples = c.count("tuples", 1);
        c.values(c.product(comps, tuples, "FIELD array " + name), c.word("the array type"), "FIELD array " + name);
      }
    } else if (key == "METADATA") {
      c.skip_metadata();
    } else {
      bool printable = !key.empty() && key.size() < 64;
      for (char ch : key) printable = printable && std::isprint(static_cast<unsigned char>(ch));
      c.fail(
          printable
              ? "unexpected '" + key + "'"
              : std::string("unexpected data where a section keyword should be (a binary block of the wrong length?)"));
    }
  }
  if (!grid) read_error(file, "no DATASET UNSTRUCTURED_GRID");
  if (connectivity.size() != types.size())
    read_error(file,
               std::to_string(connectivity.size()) + " cells but " + std::to_string(types.size()) + " cell types");
  for (std::size_t e = 0; e < connectivity.size(); ++e) {
    const auto info = vtk_cell_type_info(types[e]);
    if (!info)
      read_error(file, "cell " + std::to_string(e) + " has VTK type " + std::to_string(types[e]) +
                           ", which VTK does not define");
    const int t = types[e];
    cells.push_back({static_cast<std::int64_t>(e), info->dimension, t == 9 || t == 12 || t == 8 || t == 11, "VTK",
                     info->name, t, connectivity[e], t == 8 || t == 11});
  }
  ReadMesh m = finish_read(file, std::move(points), {}, cells, cell_data, corners_2d(VertexOrder::Vtk),
                           corners_3d(VertexOrder::Vtk));
  m.single_precision_points = single;
  return m;
}

}  // namespace pillow::io
