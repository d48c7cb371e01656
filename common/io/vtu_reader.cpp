/// @file vtu_reader.cpp
/// Reading VTK XML UnstructuredGrid files (.vtu; VTK User's Guide, "VTK File
/// Formats", XML formats): DataArrays in format "ascii", inline "binary"
/// (base64 of a size header and the data) and "appended" (raw or base64),
/// uncompressed or with vtkZLibDataCompressor (header: number of blocks,
/// block size, last block size, compressed sizes), header_type UInt32 or
/// UInt64, either byte order. Errors name the file and the array.

#include "vtu_reader.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "binary_data.hpp"
#include "printable.hpp"
#include "read_mesh.hpp"
#include "tokens.hpp"
#include "vtk_types.hpp"

namespace pillow::io {

namespace {

/// One XML start tag: its position, end, and attributes.
struct XmlTag {
  std::size_t begin = 0, end = 0;  ///< '<' and one past '>'
  std::map<std::string, std::string> attributes;
  std::string attribute(const std::string& k, const std::string& fallback = "") const {
    const auto it = attributes.find(k);
    return it == attributes.end() ? fallback : it->second;
  }
};

/// The first start tag <name ...> at or after `from` before `limit`.
std::optional<XmlTag> find_tag(const std::string& text, const std::string& name, std::size_t from, std::size_t limit) {
  for (std::size_t at = text.find("<" + name, from); at != std::string::npos && at < limit;
       at = text.find("<" + name, at + 1)) {
    const char after = at + 1 + name.size() < text.size() ? text[at + 1 + name.size()] : '\0';
    if (!(std::isspace(static_cast<unsigned char>(after)) || after == '>' || after == '/')) continue;
    XmlTag t;
    t.begin = at;
    std::size_t i = at + 1 + name.size();
    while (i < text.size() && text[i] != '>') {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size() || text[i] == '>' || text[i] == '/') {
        if (i < text.size() && text[i] == '/') ++i;
        continue;
      }
      const std::size_t k0 = i;
      while (i < text.size() && text[i] != '=' && text[i] != '>' && !std::isspace(static_cast<unsigned char>(text[i])))
        ++i;
      const std::string key = text.substr(k0, i - k0);
      while (i < text.size() && (text[i] == '=' || std::isspace(static_cast<unsigned char>(text[i])))) ++i;
      if (i < text.size() && (text[i] == '"' || text[i] == '\'')) {
        const char q = text[i];
        const std::size_t v0 = ++i;
        while (i < text.size() && text[i] != q) ++i;
        t.attributes[key] = text.substr(v0, i - v0);
        if (i < text.size()) ++i;
      }
    }
    if (i >= text.size()) return std::nullopt;
    t.end = i + 1;
    return t;
  }
  return std::nullopt;
}

/// Everything needed to decode the arrays of one .vtu file.
struct VtuContext {
  std::string file;
  const std::string* text = nullptr;
  bool big_endian = false;
  NumberType header{4, NumberType::Unsigned};
  bool zlib = false;
  std::size_t appended = std::string::npos;  ///< first byte after '_'
  bool appended_base64 = false;
  std::vector<std::size_t> offsets;  ///< every appended array's offset, sorted (base64 block ends)
  std::uint64_t inflate_budget = std::numeric_limits<std::uint64_t>::max();  ///< bytes zlib blocks may still inflate to
};

/// A non-negative decimal offset, or nullopt.
std::optional<std::size_t> parse_offset(const std::string& s) {
  if (s.empty() || s.size() > 18) return std::nullopt;
  std::size_t v = 0;
  for (char ch : s) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) return std::nullopt;
    v = v * 10 + static_cast<std::size_t>(ch - '0');
  }
  return v;
}

/// Size header then data, as the binary encodings lay them out; returns the (inflated) data bytes.
Bytes unpack_binary(VtuContext& c, const unsigned char* p, std::size_t n, const std::string& what) {
  const auto h = static_cast<std::size_t>(c.header.size);
  auto header_value = [&](std::size_t k) -> std::size_t {
    if ((k + 1) * h > n) read_error(c.file, what + ": the binary block is shorter than its header");
    return static_cast<std::size_t>(decode_unsigned(p + k * h, c.header.size, c.big_endian));
  };
  if (!c.zlib) {
    const std::size_t bytes = header_value(0);
    if (bytes > n - h)
      read_error(c.file,
                 what + ": " + std::to_string(bytes) + " bytes announced, " + std::to_string(n - h) + " present");
    return Bytes(p + h, p + h + bytes);
  }
  const std::size_t blocks = header_value(0), block = header_value(1), last = header_value(2);
  if (blocks > n / h)
    read_error(c.file, what + ": " + std::to_string(blocks) + " compressed blocks announced, the data is shorter");
  std::size_t at = (3 + blocks) * h;
  if (at > n) read_error(c.file, what + ": the compression header is cut short");
  Bytes out;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t size = header_value(3 + b);
    const std::size_t full = b + 1 == blocks && last ? last : block;
    if (size > n - at) read_error(c.file, what + ": compressed block " + std::to_string(b) + " runs past the data");
    if (full > 1032 * size + 64)  // zlib's deflate expands at most 1032:1
      read_error(c.file, what + ": compressed block " + std::to_string(b) + " announces " + std::to_string(full) +
                             " bytes from " + std::to_string(size) + ", more than zlib can");
    if (full > c.inflate_budget)
      read_error(c.file, what + ": the compressed data inflate to more than --max-memory allows to read");
    c.inflate_budget -= full;
    try {
      const Bytes part = zlib_uncompress(p + at, size, full);
      out.insert(out.end(), part.begin(), part.end());
    } catch (const std::invalid_argument& e) {
      read_error(c.file, what + ": " + e.what());
    }
    at += size;
  }
  return out;
}

/// The values of one DataArray, whatever its format.
std::vector<double> read_data_array(VtuContext& c, const XmlTag& tag, const std::string& what) {
  const std::string& text = *c.text;
  const auto type = vtk_xml_type(tag.attribute("type"));
  if (!type) read_error(c.file, what + ": DataArray type '" + tag.attribute("type") + "' is not read");
  const std::string format = tag.attribute("format", "ascii");
  // The array's text, without the <InformationKey> elements VTK writes into it (range metadata).
  auto content = [&]() -> std::string {
    const std::size_t e = text.find("</DataArray>", tag.end);
    if (text[tag.end - 2] == '/') return "";
    if (e == std::string::npos) read_error(c.file, what + ": DataArray is not closed");
    std::string s = text.substr(tag.end, e - tag.end);
    for (std::size_t k; (k = s.find("<InformationKey")) != std::string::npos;) {
      const std::size_t close = s.find('>', k);
      if (close == std::string::npos) read_error(c.file, what + ": an <InformationKey> is not closed");
      const std::size_t end = s[close - 1] == '/' ? close + 1 : s.find("</InformationKey>", close);
      if (end == std::string::npos) read_error(c.file, what + ": an <InformationKey> is not closed");
      s.erase(k, (s[close - 1] == '/' ? end : end + 17) - k);
    }
    if (s.find('<') != std::string::npos) read_error(c.file, what + ": unexpected markup inside the DataArray");
    return s;
  };
  if (format == "ascii") {
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(tag.end), '\n'));
    Tokens t = tokenize(c.file, content(), line);
    std::vector<double> v;
    v.reserve(t.items.size());
    while (!t.done()) v.push_back(t.real("a value of " + what));
    return v;
  }
  Bytes packed;
  if (format == "binary") {
    try {
      packed = base64_decode(content());
    } catch (const std::invalid_argument& e) {
      read_error(c.file, what + ": " + e.what());
    }
  } else if (format == "appended") {
    if (c.appended == std::string::npos) read_error(c.file, what + ": format=\"appended\" but no <AppendedData>");
    const auto parsed = parse_offset(tag.attribute("offset"));
    if (!parsed)
      read_error(c.file,
                 what + ": appended DataArray without a valid offset (found " + excerpt(tag.attribute("offset")) + ")");
    const std::size_t off = *parsed;
    if (off > text.size() - c.appended)
      read_error(c.file, what + ": offset " + std::to_string(off) + " is past the appended data");
    const std::size_t start = c.appended + off;
    if (c.appended_base64) {
      auto next = std::upper_bound(c.offsets.begin(), c.offsets.end(), off);
      std::size_t end = next == c.offsets.end() ? text.find("</AppendedData>", start) : c.appended + *next;
      if (end == std::string::npos) end = text.size();
      try {
        packed = base64_decode(text.substr(start, end - start));
      } catch (const std::invalid_argument& e) {
        read_error(c.file, what + ": " + e.what());
      }
    } else {
      packed.assign(text.begin() + static_cast<std::ptrdiff_t>(start), text.end());
    }
  } else {
    read_error(c.file, what + ": DataArray format '" + format + "' is not read");
  }
  const Bytes data = unpack_binary(c, packed.data(), packed.size(), what);
  if (data.size() % static_cast<std::size_t>(type->size) != 0)
    read_error(c.file, what + ": " + std::to_string(data.size()) + " bytes is not a whole number of values");
  return decode_numbers(data.data(), data.size(), data.size() / static_cast<std::size_t>(type->size), *type,
                        c.big_endian);
}

}  // namespace

/// Read a VTK XML unstructured grid of quads or hexes (first Piece).
/// @param max_inflated  bytes that compressed arrays may inflate to, in all
/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_vtu(const std::string& file, const std::string& text, std::uint64_t max_inflated) {
  const auto root = find_tag(text, "VTKFile", 0, text.size());
  if (!root || root->attribute("type") != "UnstructuredGrid") read_error(file, "not a VTK XML UnstructuredGrid file");
  VtuContext c;
  c.file = file;
  c.inflate_budget = max_inflated;
  c.text = &text;
  c.big_endian = root->attribute("byte_order", "LittleEndian") == "BigEndian";
  const std::string ht = root->attribute("header_type", "UInt32");
  if (ht == "UInt64")
    c.header = {8, NumberType::Unsigned};
  else if (ht != "UInt32")
    read_error(file, "header_type " + ht + " is not read");
  const std::string comp = root->attribute("compressor");
  if (comp == "vtkZLibDataCompressor")
    c.zlib = true;
  else if (!comp.empty())
    read_error(file, "compressor " + comp + " is not read (only vtkZLibDataCompressor)");
  const auto app = find_tag(text, "AppendedData", 0, text.size());
  const std::size_t xml_end = app ? app->begin : text.size();
  if (app) {
    const std::size_t u = text.find('_', app->end);
    if (u == std::string::npos) read_error(file, "<AppendedData> without its '_' marker");
    c.appended = u + 1;
    c.appended_base64 = app->attribute("encoding") == "base64";
    for (auto t = find_tag(text, "DataArray", 0, xml_end); t; t = find_tag(text, "DataArray", t->end, xml_end))
      if (t->attribute("format") == "appended") {
        const auto off = parse_offset(t->attribute("offset"));
        if (!off)
          read_error(file, "DataArray " + t->attribute("Name") + ": appended without a valid offset (found " +
                               excerpt(t->attribute("offset")) + ")");
        c.offsets.push_back(*off);
      }
    std::sort(c.offsets.begin(), c.offsets.end());
  }
  const auto piece = find_tag(text, "Piece", 0, xml_end);
  if (!piece) read_error(file, "no <Piece>");
  const auto pts = find_tag(text, "Points", piece->end, xml_end);
  if (!pts) read_error(file, "no <Points>");
  const auto parr = find_tag(text, "DataArray", pts->end, xml_end);
  if (!parr) read_error(file, "no DataArray in <Points>");
  const auto pv = read_data_array(c, *parr, "Points");
  if (pv.size() % 3) read_error(file, "Points: " + std::to_string(pv.size()) + " values is not a multiple of 3");
  std::vector<Eigen::Vector3d> points(pv.size() / 3);
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = Eigen::Vector3d(pv[3 * k], pv[3 * k + 1], pv[3 * k + 2]);
  const auto cells_tag = find_tag(text, "Cells", piece->end, xml_end);
  if (!cells_tag) read_error(file, "no <Cells>");
  const std::size_t cells_end = std::min(xml_end, text.find("</Cells>", cells_tag->end));
  std::map<std::string, std::vector<double>> arrays;
  for (auto t = find_tag(text, "DataArray", cells_tag->end, cells_end); t;
       t = find_tag(text, "DataArray", t->end, cells_end)) {
    const std::string name = t->attribute("Name");
    if (name == "connectivity" || name == "offsets" || name == "types") arrays[name] = read_data_array(c, *t, name);
  }
  for (const char* need : {"connectivity", "offsets", "types"})
    if (!arrays.count(need)) read_error(file, std::string("no DataArray named ") + need + " in <Cells>");
  const auto& con = arrays["connectivity"];
  const auto& off = arrays["offsets"];
  const auto& types = arrays["types"];
  if (off.size() != types.size())
    read_error(file, std::to_string(off.size()) + " offsets but " + std::to_string(types.size()) + " cell types");
  std::vector<FileCell> cells;
  cells.reserve(off.size());
  std::size_t previous = 0;
  for (std::size_t e = 0; e < off.size(); ++e) {
    const std::int64_t oi = integer_value(off[e], file, [&] { return "offsets: offset of cell " + std::to_string(e); });
    if (oi < static_cast<std::int64_t>(previous) || oi > static_cast<std::int64_t>(con.size()))
      read_error(file, "offsets: offset " + std::to_string(oi) + " of cell " + std::to_string(e) +
                           " out of order or past the connectivity");
    const auto o = static_cast<std::size_t>(oi);
    const auto t = static_cast<int>(std::clamp<std::int64_t>(
        integer_value(types[e], file, [&] { return "types: cell " + std::to_string(e); }), -1, 1000));
    const auto info = vtk_cell_type_info(t);
    if (!info)
      read_error(file,
                 "cell " + std::to_string(e) + " has VTK type " + std::to_string(t) + ", which VTK does not define");
    std::vector<std::int64_t> nodes;
    nodes.reserve(o - previous);
    for (std::size_t k = previous; k < o; ++k)
      nodes.push_back(integer_value(con[k], file, [&] { return "connectivity of cell " + std::to_string(e); }));
    cells.push_back({static_cast<std::int64_t>(e), info->dimension, t == 9 || t == 12 || t == 8 || t == 11, "VTK",
                     info->name, t, std::move(nodes), t == 8 || t == 11});
    previous = o;
  }
  std::map<std::string, std::vector<double>> cell_data;
  if (const auto cd = find_tag(text, "CellData", piece->end, xml_end); cd && text[cd->end - 2] != '/') {
    const std::size_t cd_end = std::min(xml_end, text.find("</CellData>", cd->end));
    for (auto t = find_tag(text, "DataArray", cd->end, cd_end); t; t = find_tag(text, "DataArray", t->end, cd_end)) {
      const std::string name = t->attribute("Name");
      if (name.empty() || t->attribute("NumberOfComponents", "1") != "1") continue;
      cell_data[name] = read_data_array(c, *t, name);
    }
  }
  ReadMesh m = finish_read(file, std::move(points), {}, cells, cell_data, corners_2d(VertexOrder::Vtk),
                           corners_3d(VertexOrder::Vtk));
  m.single_precision_points = parr->attribute("type") == "Float32";
  return m;
}

}  // namespace pillow::io
