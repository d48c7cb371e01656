/// @file demo2d.cpp
/// `pillowref demo2d` (see demo2d.hpp).

#include "../common/app/front_ends.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "../common/io/output_file.hpp"
#include "step_page.hpp"
#include "step_pictures.hpp"

namespace pillow::app {

namespace {
std::string pair_name(const SlicePair& p) {
  std::string s = "{";
  for (int l = 0; l < p.layers; ++l) {
    if (l) s += ',';
    s += std::to_string(p.first_layer + l);
  }
  s += '}';
  return s;
}
}  // namespace

int run_demo2d(const RefineRequest& q, const std::string& dir, std::ostream& out) {
  auto problem = build_problem<2>(q);  // no structured binding: clang 14 cannot capture one in a lambda
  const UniformRefinementZone<2> zone = std::move(problem.second);
  const auto shared_grid = std::make_shared<const StructuredGrid<2>>(std::move(problem.first));
  const StructuredGrid<2>& grid = *shared_grid;
  const RefinementOptions opt = refinement_options<2>(q);
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  for (const auto& f : fs::directory_iterator(dir))  // pictures of an earlier run
    if (f.path().filename().string().rfind("step-", 0) == 0 && f.path().extension() == ".svg") fs::remove(f.path());
  std::vector<StepRecord> steps;
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  auto emit = [&](const std::string& title, const std::string& counts, const std::string& svg,
                  nlohmann::ordered_json info) {
    std::ostringstream name;
    name << "step-" << std::setw(3) << std::setfill('0') << steps.size() + 1 << ".svg";
    io::write_file_atomically((fs::path(dir) / name.str()).string(), svg);
    steps.push_back({name.str(), title, counts});
    info["file"] = name.str();
    info["title"] = title;
    json.push_back(info);
  };
  const std::string alt(1, to_char(opt.alternative));
  {
    const Mesh<2> initial(shared_grid);
    const std::string title = "The grid and Ω_URZ (Alternative " + alt + ")";
    const std::string counts =
        std::to_string(grid.cell_count()) + " cells, " + std::to_string(zone.size()) + " selected";
    emit(title, counts,
         mesh_svg(initial, role_fills(initial, zone, {}, palette::urz), title, {counts}, {{palette::urz, "Ω_URZ"}}),
         {{"kind", "grid"}, {"elements", initial.element_count()}});
  }
  int pairs = 0;
  ElementId before = 0;
  RefinementObserver<2> observer;
  observer.selected = [&](const Mesh<2>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
    ++pairs;
    before = mesh.element_count();
    std::vector<ElementId> in_s = s.elements;
    std::sort(in_s.begin(), in_s.end());
    const std::string title = "Pass X" + std::to_string(pass + 1) + " (rule " +
                              (rule == RefinementRule::B ? "B" : "C") + "), slice pair " + pair_name(s.pair) +
                              ": the shrink set S";
    const std::string counts = "|S| = " + std::to_string(s.elements.size()) +
                               " elements, |F| = " + std::to_string(s.surface.size()) + " faces to pillow";
    emit(title, counts,
         mesh_svg(mesh, role_fills(mesh, zone, in_s, palette::shrink_set), title, {counts},
                  {{palette::shrink_set, "shrink set S"}, {palette::urz, "from Ω_URZ cells"}}),
         {{"kind", "shrink set"},
          {"pass", pass + 1},
          {"pair", pair_name(s.pair)},
          {"shrink_set", s.elements.size()},
          {"surface", s.surface.size()},
          {"elements", mesh.element_count()}});
  };
  observer.pillowed = [&](const Mesh<2>& mesh, const ShrinkSet& s, const PairRecord& rec) {
    std::vector<ElementId> created;
    for (ElementId e = before; e < mesh.element_count(); ++e) created.push_back(e);
    const std::string title =
        "Pass X" + std::to_string(rec.pass + 1) + ", slice pair " + pair_name(s.pair) + ": after the pillow";
    std::string counts = "+";  // appended: GCC 12 warns (-Wrestrict, falsely) on "+" + std::string
    counts += std::to_string(rec.surface_faces) + " elements, " + std::to_string(mesh.element_count()) + " in all";
    emit(title, counts,
         mesh_svg(mesh, role_fills(mesh, zone, created, palette::created), title, {counts},
                  {{palette::created, "made by this pillow"}, {palette::urz, "from Ω_URZ cells"}}),
         {{"kind", "pillow"},
          {"pass", rec.pass + 1},
          {"pair", pair_name(s.pair)},
          {"new_elements", rec.surface_faces},
          {"elements", mesh.element_count()}});
  };
  const RefinementResult<2> r = two_refine<2>(shared_grid, zone, opt, observer);
  {
    std::vector<LegendEntry> legend;
    const std::vector<std::string> fills = count_fills(r.mesh, zone, legend);
    const std::string title = "The final mesh: each cell coloured by the number of elements it became";
    const std::string counts =
        std::to_string(r.mesh.element_count()) + " elements from " + std::to_string(grid.cell_count()) + " cells";
    emit(title, counts, mesh_svg(r.mesh, fills, title, {counts}, legend),
         {{"kind", "final"}, {"elements", r.mesh.element_count()}});
  }
  nlohmann::ordered_json doc{{"alternative", alt}, {"processed_pairs", pairs}, {"steps", json}};
  io::write_file_atomically((fs::path(dir) / "steps.json").string(), doc.dump(2) + "\n");
  io::write_file_atomically((fs::path(dir) / "index.html").string(),
                            step_page("Two-refinement by pillowing, step by step (Alternative " + alt + ")", steps));
  out << "wrote " << steps.size() << " steps (" << pairs << " processed slice pairs) and "
      << (fs::path(dir) / "index.html").string() << "\n";
  return 0;
}

}  // namespace pillow::app
