#pragma once
/// @file quality_command.hpp
/// `pillowref quality MESH [-o OUT] [--json REPORT]`: every quality metric
/// (quality/metrics.hpp) of a quad or hex mesh read from a file, printed as
/// minimum, mean, maximum and histogram, and optionally written back with
/// the metrics as cell data.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "../io/output_file.hpp"
#include "input_mesh.hpp"
#include "memory_budget.hpp"
#include "../io/mesh_reader.hpp"
#include "../io/mesh_writer.hpp"
#include "../quality/quality_report.hpp"

namespace pillow::app {

struct QualityRequest {
  std::string mesh;
  std::string output;  ///< .vtu or .vtk with the metrics as cell data
  std::string json;
  std::string max_memory;  ///< --max-memory; empty: the memory available
  bool allow_special_files = false;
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
  std::unique_ptr<io::OutputFile> mesh_file = q.output.empty() ? nullptr : io::open_mesh_output(q.output);
  std::unique_ptr<io::OutputFile> json_file = q.json.empty() ? nullptr : std::make_unique<io::OutputFile>(q.json);
  const QualityReport r = in_phase("measuring quality", [&] { return quality_report<D>(corners); });
  std::vector<io::OutputFile*> outputs;
  if (mesh_file) {
    io::CellFields fields;
    for (std::size_t k = 0; k < all_metrics.size(); ++k) fields.push_back({std::string(metric_name(all_metrics[k])), false, r.values[k]});
    in_phase("writing " + q.output, [&] { io::write_mesh<D>(*mesh_file, io::MeshArrays<D>{points, cells}, fields); });
    outputs.push_back(mesh_file.get());
  }
  if (json_file) {
    json_file->stream() << to_json(r).dump(2) << "\n";
    outputs.push_back(json_file.get());
  }
  io::commit_together(outputs);
  out << q.mesh << ": " << cells.size() << (D == 2 ? " quads" : " hexes") << ", " << points.size() << " nodes\n" << to_table(r);
  return 0;
}

inline int run_quality(const QualityRequest& q, std::ostream& out) {
  const io::ReadMesh m = read_input_mesh(q.mesh, q.max_memory, q.allow_special_files);
  io::require_only_cubes(m, q.mesh);
  io::require_finite_points(m, q.mesh);
  return m.dimension == 2 ? run_quality_d<2>(q, m, out) : run_quality_d<3>(q, m, out);
}

}  // namespace pillow::app
