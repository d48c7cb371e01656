/// @file read_mesh.cpp
/// The readers' common end (read_mesh.hpp).

#include "read_mesh.hpp"

namespace pillow::io {

[[noreturn]] void read_error(const std::string& file, const std::string& what) {
  throw std::runtime_error(printable(file + ": " + what));
}

std::int64_t integer_value(double v, const std::string& file, const std::string& what) {
  if (!(std::abs(v) <= 9007199254740992.0) || v != std::floor(v))
    read_error(file, what + ": " + std::to_string(v) + " is not an integer in range");
  return static_cast<std::int64_t>(v);
}

void require_finite_points(const ReadMesh& m, const std::string& file) {
  for (std::size_t n = 0; n < m.points.size(); ++n)
    for (int d = 0; d < 3; ++d)
      if (!(std::abs(m.points[n][d]) <= kMaxCoordinate)) {
        char v[32];
        std::snprintf(v, sizeof v, "%.6g", m.points[n][d]);
        read_error(file, "node " + std::to_string(m.node_ids[n]) + " has coordinate " + v +
                             (std::isfinite(m.points[n][d]) ? ", beyond +-1e100" : ", not a finite number") +
                             " (bad_coordinate; pillowref check lists every such node)");
      }
}

void require_only_cubes(const ReadMesh& m, const std::string& file) {
  if (!m.other_cells.empty())
    read_error(file, "element " + std::to_string(m.other_cells.front().id) + " is a " + m.other_cells.front().type +
                         "; only quad and hex meshes are read here (pillowref check reports such cells)");
}

ReadMesh finish_read(const std::string& file, std::vector<Eigen::Vector3d> points, std::vector<std::int64_t> node_ids,
                     const std::vector<FileCell>& cells, const std::map<std::string, std::vector<double>>& cell_data,
                     const std::array<int, 4>& to_internal_2d, const std::array<int, 8>& to_internal_3d) {
  ReadMesh m;
  m.points = std::move(points);
  m.node_ids = std::move(node_ids);
  if (m.node_ids.empty())
    for (std::size_t n = 0; n < m.points.size(); ++n) m.node_ids.push_back(static_cast<std::int64_t>(n));
  for (const FileCell& c : cells) m.dimension = std::max(m.dimension, c.dimension);
  if (cells.empty()) read_error(file, "the mesh has no cells");
  if (m.dimension < 2) read_error(file, "the mesh has no quads or hexes (its cells are points or lines)");
  for (const auto& [name, values] : cell_data)
    if (values.size() != cells.size())
      read_error(file, "cell array " + name + " has " + std::to_string(values.size()) + " values for " +
                           std::to_string(cells.size()) + " cells");
  const std::size_t corners = std::size_t{1} << m.dimension;
  m.cells.reserve(cells.size());
  m.cell_ids.reserve(cells.size());
  std::vector<std::pair<const std::vector<double>*, std::vector<double>*>> arrays;  // each array, read -> kept
  for (const auto& [name, values] : cell_data) arrays.emplace_back(&values, &m.cell_data[name]);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const FileCell& c = cells[k];
    if (c.dimension < m.dimension) {
      ++m.lower_dimensional_cells;
      continue;
    }
    if (!c.cube) {
      m.other_cells.push_back({c.id, c.type()});
      continue;
    }
    if (c.nodes.size() != corners)
      read_error(file, "element " + std::to_string(c.id) + " has " + std::to_string(c.nodes.size()) + " nodes, a " +
                           c.type() + " needs " + std::to_string(corners));
    std::vector<std::int64_t> internal(corners);
    for (std::size_t v = 0; v < corners; ++v) {
      const std::int64_t n = c.nodes[v];
      if (n < 0 || n >= static_cast<std::int64_t>(m.points.size()))
        read_error(file, "element " + std::to_string(c.id) + " refers to a node that is not in the file (position " +
                             std::to_string(n) + " of " + std::to_string(m.points.size()) + ")");
      internal[c.bit_order ? v : static_cast<std::size_t>(m.dimension == 2 ? to_internal_2d[v] : to_internal_3d[v])] =
          n;
    }
    m.cells.push_back(std::move(internal));
    m.cell_ids.push_back(c.id);
    for (const auto& [from, to] : arrays) to->push_back((*from)[k]);
  }
  if (m.cells.empty() && m.other_cells.empty()) read_error(file, "the mesh has no quads or hexes");
  if (m.dimension == 2 && !m.points.empty()) {  // quads must lie in a plane z = const (to 1e-9 of the mesh's extent)
    Eigen::Vector3d lo = m.points.front(), hi = lo;
    for (const auto& p : m.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double tol = 1e-9 * (hi - lo).norm();
    for (std::size_t n = 0; n < m.points.size(); ++n)
      if (!(std::abs(m.points[n].z() - m.points.front().z()) <= tol)) {
        char z[32];
        std::snprintf(z, sizeof z, "%.10g", m.points.front().z());
        read_error(file, "node " + std::to_string(m.node_ids[n]) + " of a quad mesh is off the plane z = " + z +
                             " of the first node (quad meshes are read in a plane z = constant)");
      }
  }
  return m;
}

}  // namespace pillow::io
