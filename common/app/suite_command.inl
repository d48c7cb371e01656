#pragma once
/// @file suite_command.inl
/// Body of write_case() (suite_command.hpp): one case of the kit.

#include <nlohmann/json.hpp>

#include "../check/external/cell_pattern.hpp"
#include "../check/external/mesh_check.hpp"
#include "conformance_case_files.hpp"
#include "input_mesh.hpp"
#include "suite_command.hpp"

namespace pillow::app {

template <int D>
CaseRecord write_case(const ConformanceCase& c, const std::filesystem::path& case_dir) {
  RefineRequest q = c.request;
  if (c.nodes != CaseNodes::Uniform) {
    write_kit_file(case_dir / "nodes.txt", generated_nodes(c.nodes, q.grid));
    q.nodes_file = (case_dir / "nodes.txt").string();
  }
  auto [built, zone] = build_problem<D>(q);
  const auto grid = std::make_shared<const StructuredGrid<D>>(std::move(built));
  const RefinementOptions opt = refinement_options<D>(q);
  SmoothOptions none;
  none.method = SmoothMethod::None;
  const Refined<D> r = refine_problem<D>(grid, zone, opt, none, false);
  for (const check::Report& rep : r.summary.claims)
    if (!rep.ok)
      throw std::runtime_error("suite: case " + c.name + ": claim " + std::string(check::claim_name(rep.claim)) +
                               " fails on the reference: " + rep.first);
  // The input, as any implementation takes it.
  CaseInput in;
  in.name = c.name;
  in.description = c.description;
  for (int d = 0; d < D; ++d) in.grid.push_back(grid->extent(d));
  in.nodes = c.nodes != CaseNodes::Uniform;
  for (std::int64_t id = 0; id < grid->cell_count(); ++id)
    if (zone.contains(id)) {
      const Index<D> ix = grid->cell_index(id);
      in.cells.emplace_back(ix.begin(), ix.end());
    }
  in.alternative = to_char(opt.alternative);
  for (int a : pass_axes<D>(opt)) in.axes.push_back(a + 1);
  in.pair_offset = opt.pair_offset;
  in.whole_cell = q.whole_cell;
  in.saddle_repair = q.saddle_repair;
  in.refinement = q.refinement;
  write_case_input(case_dir, in);
  // The reference mesh, then the answers from the mesh as written and read back.
  const std::filesystem::path vtu = case_dir / "reference.vtu";
  const Mesh<D>& mesh = r.checked.result.mesh;
  io::write_mesh<D>(vtu.string(), io::MeshArrays<D>{mesh.points(), mesh.elements()}, r.fields);
  const io::ReadMesh back = read_input_mesh(vtu.string(), "", false);
  const check::OriginalDomain<D> domain = check::original_from_grid<D>(*grid, &zone);
  check::MeshCheckOptions copt;
  copt.expect = q.refinement;
  const check::CheckedMesh<D> checked = check::checked_mesh<D>(back, vtu.string(), domain, copt);
  if (!checked.report.ok())
    throw std::runtime_error("suite: case " + c.name + ": the reference fails pillowref check: " +
                             checked.report.violations.front().message);
  const std::vector<std::uint64_t> patterns =
      check::cell_patterns<D>(checked.mesh, checked.topology, domain, checked.cell_of);
  std::vector<std::int64_t> per_cell(domain.cells.size(), 0), per_parent(domain.cells.size(), 0);
  for (std::int64_t k : checked.cell_of)
    if (k >= 0) ++per_cell[static_cast<std::size_t>(k)];
  for (double k : back.cell_data.at("original_cell")) ++per_parent[static_cast<std::size_t>(k)];
  CaseAnswers ans;
  ans.summary = r.summary;
  ans.nodes = static_cast<std::int64_t>(mesh.points().size());
  for (std::size_t k = 0; k < domain.cells.size(); ++k)
    ans.cells.push_back({std::vector<int>(domain.cell_index[k].begin(), domain.cell_index[k].end()),
                         domain.selected[k] != 0, per_cell[k], per_parent[k],
                         check::pattern_text(patterns[k])});
  write_case_answers(case_dir, ans);
  return {c.name, c.description, D, r.summary.urz_cells, r.summary.elements};
}

}  // namespace pillow::app
