#pragma once
/// @file quality_command.hpp
/// `pillowref quality MESH [-o OUT] [--json REPORT]`: every quality metric
/// (quality/metrics.hpp) of a quad or hex mesh read from a file, printed as
/// minimum, mean, maximum and histogram, and optionally written back with
/// the metrics as cell data.

#include <iostream>
#include <string>
#include <vector>

#include "../io/atomic_file.hpp"
#include "../io/mesh_reader.hpp"
#include "../io/mesh_writer.hpp"
#include "../quality/quality_report.hpp"

namespace pillow::app {

struct QualityRequest {
  std::string mesh;
  std::string output;  ///< .vtu or .vtk with the metrics as cell data
  std::string json;
};

template <int D>
int run_quality_d(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out) {
  std::vector<Point<D>> points;
  for (const auto& p : m.points) points.push_back(p.template head<D>());
  std::vector<std::array<NodeId, Cube<D>::corners>> cells;
  std::vector<CornerPoints<D>> corners;
  for (const auto& c : m.cells) {
    std::array<NodeId, Cube<D>::corners> v{};
    CornerPoints<D> x;
    for (int k = 0; k < Cube<D>::corners; ++k) {
      v[k] = static_cast<NodeId>(c[static_cast<std::size_t>(k)]);
      x[k] = points[static_cast<std::size_t>(v[k])];
    }
    cells.push_back(v);
    corners.push_back(x);
  }
  const QualityReport r = quality_report<D>(corners);
  out << q.mesh << ": " << cells.size() << (D == 2 ? " quads" : " hexes") << ", " << points.size() << " nodes\n" << to_table(r);
  if (!q.output.empty()) {
    io::CellFields fields;
    for (std::size_t k = 0; k < all_metrics.size(); ++k) fields.push_back({std::string(metric_name(all_metrics[k])), false, r.values[k]});
    io::write_mesh<D>(q.output, io::MeshArrays<D>{points, cells}, fields);
  }
  if (!q.json.empty()) io::write_file_atomically(q.json, to_json(r).dump(2) + "\n");
  return 0;
}

inline int run_quality(const QualityRequest& q, std::ostream& out) {
  const io::ReadMesh m = io::read_mesh(q.mesh);
  io::require_only_cubes(m, q.mesh);
  return m.dimension == 2 ? run_quality_d<2>(q, m, out) : run_quality_d<3>(q, m, out);
}

}  // namespace pillow::app
