#pragma once
/// @file quality_command.inl
/// Body of run_quality_d() (quality_command.hpp).

#include "quality_command.hpp"

namespace pillow::app {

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
    for (std::size_t k = 0; k < all_metrics.size(); ++k)
      fields.push_back({std::string(metric_name(all_metrics[k])), false, r.values[k]});
    in_phase("writing " + q.output, [&] { io::write_mesh<D>(*mesh_file, io::MeshArrays<D>{points, cells}, fields); });
    outputs.push_back(mesh_file.get());
  }
  if (json_file) {
    json_file->stream() << quality_json(r);
    outputs.push_back(json_file.get());
  }
  io::commit_together(outputs);
  out << q.mesh << ": " << cells.size() << (D == 2 ? " quads" : " hexes") << ", " << points.size() << " nodes\n"
      << to_table(r);
  return 0;
}

}  // namespace pillow::app
