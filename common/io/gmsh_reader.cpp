/// @file gmsh_reader.cpp
/// Reading Gmsh meshes (Gmsh reference manual, "MSH file format"): version
/// 4.1 ASCII ($Entities read past; $Nodes and $Elements in entity blocks)
/// and version 2.2 ASCII (the legacy format: one line per node and per
/// element). $ElementData views with one component become cell data, named
/// by their string tag. Other sections are read past. Errors name the file
/// and the line.

#include "gmsh_reader.hpp"

#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "binary_data.hpp"
#include "printable.hpp"
#include "read_mesh.hpp"
#include "tokens.hpp"

namespace pillow::io {

GmshElementType gmsh_element_type(int t) {
  static const GmshElementType table[] = {
      {0, 0, ""},
      {2, 1, "line"},
      {3, 2, "triangle"},
      {4, 2, "quadrangle"},
      {4, 3, "tetrahedron"},
      {8, 3, "hexahedron"},
      {6, 3, "prism"},
      {5, 3, "pyramid"},
      {3, 1, "3-node line"},
      {6, 2, "6-node triangle"},
      {9, 2, "9-node quadrangle"},
      {10, 3, "10-node tetrahedron"},
      {27, 3, "27-node hexahedron"},
      {18, 3, "18-node prism"},
      {14, 3, "14-node pyramid"},
      {1, 0, "point"},
      {8, 2, "8-node quadrangle"},
      {20, 3, "20-node hexahedron"},
      {15, 3, "15-node prism"},
      {13, 3, "13-node pyramid"},
  };
  return t >= 1 && t <= 19 ? table[t] : GmshElementType{};
}

namespace {

/// Skip to the token `$End<section>`.
void skip_section(Tokens& t, const std::string& section) {
  const std::string end = "$End" + section.substr(1);
  while (t.next(end) != end) {
  }
}

void read_gmsh_element_data(Tokens& t, const std::unordered_map<std::int64_t, std::size_t>& element_index,
                            std::map<std::string, std::vector<double>>& data, std::size_t cells) {
  const std::size_t strings = t.count("string tags", 1);
  std::string name = "element_data";
  for (std::size_t k = 0; k < strings; ++k) {
    std::string s = t.next("a string tag");
    while (s.size() > 1 && s.front() == '"' && s.back() != '"') {  // quoted names may hold spaces
      s += ' ';
      s.append(t.next("the rest of a string tag"));
    }
    if (k == 0) name = s.size() >= 2 && s.front() == '"' ? s.substr(1, s.size() - 2) : s;
  }
  const std::size_t reals = t.count("real tags", 1);
  for (std::size_t k = 0; k < reals; ++k) t.real("a real tag");
  const std::size_t ints = t.count("integer tags", 1);
  std::vector<std::int64_t> it;
  for (std::size_t k = 0; k < ints; ++k) it.push_back(t.integer("an integer tag"));
  const std::int64_t comps = ints > 1 ? it[1] : 1, n = ints > 2 ? it[2] : 0;
  if (comps < 1 || n < 0 || static_cast<std::size_t>(n) > t.left() / (1 + static_cast<std::size_t>(comps)))
    read_error(t.file, t.where() + ": $ElementData " + name + " announces more values than the file holds");
  std::vector<double> values(cells, std::nan(""));  // elements the view leaves out have no value
  for (std::int64_t k = 0; k < n; ++k) {
    const int l = t.line();
    const auto tag = t.integer("an element tag");
    std::vector<double> v;
    for (std::int64_t j = 0; j < comps; ++j) v.push_back(t.real("a value of " + name));
    const auto it2 = element_index.find(tag);
    if (it2 == element_index.end())
      read_error(t.file, "line " + std::to_string(l) + ": $ElementData " + name + " for element " +
                             std::to_string(tag) + ", which is not in $Elements");
    values[it2->second] = v[0];
  }
  t.expect("$EndElementData");
  if (comps == 1) data[name] = std::move(values);
}

}  // namespace

namespace {

/// One MSH file being read: its tokens, and the nodes, elements and
/// $ElementData positions found so far (the sections may come in any order;
/// element node tags are resolved and $ElementData read once all are in).
struct GmshFile {
  std::string file;
  Tokens t;
  bool v4 = false;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::int64_t> node_tags;
  std::unordered_map<std::int64_t, std::size_t> node_index;
  std::vector<FileCell> cells;
  std::vector<std::vector<std::int64_t>> cell_tags;       ///< node tags of each cell
  std::vector<std::pair<std::size_t, int>> pending_data;  ///< $ElementData positions

  /// $MeshFormat: version 4.1 or 2.x, ASCII.
  void format() {
    if (t.done() || t.peek() != "$MeshFormat") read_error(file, "line 1: not a Gmsh MSH file (no $MeshFormat)");
    t.next("$MeshFormat");
    const int vline = t.line();
    const std::string version = t.next("the MSH version");
    const auto file_type = t.small_integer("the file type");
    t.small_integer("the data size");
    if (file_type != 0)
      read_error(file, "line " + std::to_string(vline) +
                           ": binary MSH files are not read (write ASCII: gmsh -format msh41 or Mesh.Binary = 0)");
    v4 = version.rfind("4.1", 0) == 0;
    if (!v4 && version.rfind("2.", 0) != 0)
      read_error(file, "line " + std::to_string(vline) + ": MSH version " + version + " is not read (4.1 and 2.2 are)");
    t.expect("$EndMeshFormat");
  }

  void add_node(std::int64_t tag, const Eigen::Vector3d& x, int line) {
    if (!node_index.emplace(tag, points.size()).second)
      read_error(file, "line " + std::to_string(line) + ": node " + std::to_string(tag) + " is defined twice");
    node_tags.push_back(tag);
    points.push_back(x);
  }

  void add_element(std::int64_t tag, int type, int line) {
    const GmshElementType et = gmsh_element_type(type);
    if (!et.nodes)
      read_error(file, "line " + std::to_string(line) + ": element " + std::to_string(tag) + " has Gmsh type " +
                           std::to_string(type) + ", which is not read (types 1-19 are)");
    std::vector<std::int64_t> nodes;
    for (int k = 0; k < et.nodes; ++k) nodes.push_back(t.integer("a node tag of element " + std::to_string(tag)));
    cells.push_back({tag, et.dimension, type == 3 || type == 5, "Gmsh", et.name, type, {}});
    cell_tags.push_back(std::move(nodes));
  }

  /// $Nodes of MSH 4.1: entity blocks, tags first, then coordinates.
  void nodes_v4() {
    const std::size_t blocks = t.count("node blocks", 4);
    t.count("nodes", 4);
    t.next("the minimum node tag");
    t.next("the maximum node tag");
    for (std::size_t b = 0; b < blocks; ++b) {
      const int edim = t.small_integer("an entity dimension");
      t.next("an entity tag");
      const int parametric = t.small_integer("the parametric flag");
      const std::size_t n = t.count("nodes in the block", 4);
      std::vector<std::int64_t> tags(n);
      std::vector<int> lines(n);
      for (std::size_t k = 0; k < n; ++k) {
        lines[k] = t.line();
        tags[k] = t.integer("a node tag");
      }
      for (std::size_t k = 0; k < n; ++k) {
        Eigen::Vector3d x;
        for (int d = 0; d < 3; ++d) x[d] = t.real("a node coordinate");
        for (int d = 0; parametric && d < edim; ++d) t.real("a parametric coordinate");
        add_node(tags[k], x, lines[k]);
      }
    }
    t.expect("$EndNodes");
  }

  /// $Nodes of MSH 2.2: one line a node.
  void nodes_v2() {
    const std::size_t n = t.count("nodes", 4);
    for (std::size_t k = 0; k < n; ++k) {
      const int l = t.line();
      const auto tag = t.integer("a node tag");
      Eigen::Vector3d x;
      for (int d = 0; d < 3; ++d) x[d] = t.real("a node coordinate");
      add_node(tag, x, l);
    }
    t.expect("$EndNodes");
  }

  /// $Elements of MSH 4.1: entity blocks of one type each.
  void elements_v4() {
    const std::size_t blocks = t.count("element blocks", 4);
    t.count("elements", 2);
    t.next("the minimum element tag");
    t.next("the maximum element tag");
    for (std::size_t b = 0; b < blocks; ++b) {
      t.small_integer("an entity dimension");
      t.next("an entity tag");
      const int type = t.small_integer("an element type");
      const std::size_t n = t.count("elements in the block", 2);
      for (std::size_t k = 0; k < n; ++k) {
        const int l = t.line();
        add_element(t.integer("an element tag"), type, l);
      }
    }
    t.expect("$EndElements");
  }

  /// $Elements of MSH 2.2: one line an element, with its tags.
  void elements_v2() {
    const std::size_t n = t.count("elements", 4);
    for (std::size_t k = 0; k < n; ++k) {
      const int l = t.line();
      const auto tag = t.integer("an element tag");
      const int type = t.small_integer("an element type");
      const std::size_t ntags = t.count("element tags", 1);
      for (std::size_t j = 0; j < ntags; ++j) t.next("an element tag value");
      add_element(tag, type, l);
    }
    t.expect("$EndElements");
  }

  /// Every section after $MeshFormat; unknown ones are read past.
  void sections() {
    while (!t.done()) {
      const int sline = t.line();
      const std::string section = t.next("a section");
      if (section == "$Nodes")
        v4 ? nodes_v4() : nodes_v2();
      else if (section == "$Elements")
        v4 ? elements_v4() : elements_v2();
      else if (section == "$ElementData") {
        pending_data.emplace_back(t.at, sline);
        skip_section(t, section);
      } else if (!section.empty() && section[0] == '$' && section.rfind("$End", 0) != 0) {
        skip_section(t, section);
      } else {
        read_error(file, "line " + std::to_string(sline) + ": unexpected " + excerpt(section));
      }
    }
  }

  /// Element node tags to node indices, element tags unique, then $ElementData.
  std::map<std::string, std::vector<double>> resolve() {
    for (std::size_t e = 0; e < cells.size(); ++e)
      for (std::int64_t tag : cell_tags[e]) {
        const auto it = node_index.find(tag);
        if (it == node_index.end())
          read_error(file, "element " + std::to_string(cells[e].id) + " refers to node " + std::to_string(tag) +
                               ", which is not in $Nodes");
        cells[e].nodes.push_back(static_cast<std::int64_t>(it->second));
      }
    std::unordered_map<std::int64_t, std::size_t> element_index;
    for (std::size_t e = 0; e < cells.size(); ++e)
      if (!element_index.emplace(cells[e].id, e).second)
        read_error(file, "element " + std::to_string(cells[e].id) + " is defined twice");
    std::map<std::string, std::vector<double>> cell_data;
    for (const auto& [at, line] : pending_data) {
      t.at = at;
      read_gmsh_element_data(t, element_index, cell_data, cells.size());
    }
    return cell_data;
  }
};

}  // namespace

ReadMesh read_gmsh(const std::string& file, const std::string& text) {
  GmshFile g{file, tokenize(file, text), false, {}, {}, {}, {}, {}, {}};
  g.format();
  g.sections();
  const auto cell_data = g.resolve();
  return finish_read(file, std::move(g.points), std::move(g.node_tags), g.cells, cell_data,
                     corners_2d(VertexOrder::Gmsh), corners_3d(VertexOrder::Gmsh));
}

}  // namespace pillow::io
