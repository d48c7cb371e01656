/// @file diff_command.cpp
/// pillowref diff (diff_command.hpp).

#include "diff_command.hpp"

#include "../io/output_file.hpp"
#include "conformance_case_files.hpp"
#include "input_mesh.hpp"

namespace pillow::app {

check::DiffReport diff_report(const DiffRequest& q) {
  RefineRequest region = q.region;
  std::string reference = q.reference;
  if (!q.case_dir.empty()) {
    if (!q.region.grid.empty() || !q.region.shape.empty() || !q.region.nodes_file.empty() || q.region.refinement != 2 ||
        !q.region.select.empty() || !q.region.select_files.empty() || !q.region.unselect.empty())
      throw std::invalid_argument(
          "diff: --case gives the grid, nodes, cells and refinement: drop --grid/--shape/--nodes/--select/--expect");
    region = read_case_request(q.case_dir);
    if (reference.empty()) reference = (std::filesystem::path(q.case_dir) / "reference.vtu").string();
  } else {
    if (reference.empty()) throw std::invalid_argument("diff: give the REFERENCE mesh, or --case DIR/CASE");
    if (region.grid.empty() && region.shape.empty())
      throw std::invalid_argument("diff: give the original grid (--grid, --shape) or --case DIR/CASE");
  }
  const io::ReadMesh theirs = read_input_mesh(q.theirs, q.max_memory, q.allow_special_files);
  const io::ReadMesh ref = read_input_mesh(reference, q.max_memory, q.allow_special_files);
  const int d = region.grid.empty() ? theirs.dimension : static_cast<int>(region.grid.size());
  for (const auto* m : {&theirs, &ref})
    if (m->dimension != 0 && m->dimension != d)
      throw std::invalid_argument((m == &theirs ? q.theirs : reference) + ": a " + std::to_string(m->dimension) +
                                  "D mesh, the original grid is " + std::to_string(d) + "D");
  std::unique_ptr<io::OutputFile> json_file = q.json.empty() ? nullptr : std::make_unique<io::OutputFile>(q.json);
  const check::DiffReport r = d == 2 ? diff_report_d<2>(q, region, theirs, reference, ref)
                                     : diff_report_d<3>(q, region, theirs, reference, ref);
  if (json_file) {
    json_file->stream() << check::diff_json(r);
    io::commit_together({json_file.get()});
  }
  return r;
}

int run_diff(const DiffRequest& q, std::ostream& out) {
  const check::DiffReport r = diff_report(q);
  out << check::to_text(r, q.listed);
  return r.ok() ? 0 : 3;
}

}  // namespace pillow::app
