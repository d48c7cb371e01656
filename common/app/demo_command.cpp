/// @file demo_command.cpp
/// `pillowref demo` (demo_command.hpp).

#include "demo_command.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../io/mesh_reader.hpp"
#include "../io/output_file.hpp"
#include "adapt_command.hpp"
#include "check_command.hpp"
#include "front_ends.hpp"
#include "named_shapes.hpp"

namespace pillow::app {

namespace {
/// "48 selected cells, each 8 elements; every check passes" from a check report.
std::string check_summary(const check::MeshCheckReport& r) {
  std::string s;
  for (const auto& [elements, cells] : r.selected_histogram)
    s += (s.empty() ? "" : ", ") + std::to_string(cells) + " selected cells hold " + std::to_string(elements);
  return s + "; " + (r.ok() ? std::string("every check passes") : std::to_string(r.violations.size()) + " violations");
}

/// "level 1: 404 cells, 1 248 elements, min scaled Jacobian 0.7087" per level, from a summary file.
std::vector<std::string> level_lines(const std::string& summary_file) {
  std::ifstream in(summary_file);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<std::string> lines;
  for (const auto& l : j.at("levels")) {
    std::ostringstream o;
    o << "level " << l.at("level").get<int>() << ": " << l.at("region_cells").get<long>() << " region cells, "
      << l.at("elements").get<long>() << " elements, min scaled Jacobian " << std::fixed << std::setprecision(4)
      << l.at("min_scaled_jacobian").get<double>();
    lines.push_back(o.str());
  }
  return lines;
}

/// Two adapted overlay grids (`adapt`): a circle over three levels and a sphere over two, each
/// pictured by level, on a page of their own. @return the worst exit status.
int adapted_grids(const std::filesystem::path& dir, std::ostream& out) {
  int status = 0;
  AdaptRequest circle;
  circle.base.grid = {24, 24};
  circle.geometry = {"circle:12,12,7"};
  circle.levels = 3;
  circle.base.output = (dir / "adapted-circle.vtu").string();
  circle.base.summary = (dir / "adapted-circle.json").string();
  out << "== adapt --grid 24x24 --geometry circle:12,12,7 --levels 3 -> " << circle.base.output << "\n";
  status = std::max(status, run_adapt<2>(circle, out, std::cerr));
  AdaptRequest sphere;
  sphere.base.grid = {12, 12, 12};
  sphere.geometry = {"sphere:6,6,6,3.5"};
  sphere.levels = 2;
  sphere.base.output = (dir / "adapted-sphere.vtu").string();
  sphere.base.summary = (dir / "adapted-sphere.json").string();
  out << "== adapt --grid 12x12x12 --geometry sphere:6,6,6,3.5 --levels 2 -> " << sphere.base.output << "\n";
  status = std::max(status, run_adapt<3>(sphere, out, std::cerr));
  if (status != 0) return status;
  const std::vector<std::string> circle_levels = level_lines(circle.base.summary);
  {
    io::OutputFile svg((dir / "adapted-circle.svg").string());
    svg.stream() << adapted_grid_svg(io::read_mesh(circle.base.output), "circle:12,12,7 in a 24x24 grid, 3 levels",
                                     circle_levels);
    io::commit_together({&svg});
  }
  RenderRequest r;
  r.mesh = sphere.base.output;
  r.output = (dir / "adapted-sphere.svg").string();
  r.cut = "y<6";
  r.colour = "level";
  status = std::max(status, run_render(r, out));
  std::ostringstream page;
  page << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>pillowref: adapted overlay grids</title></head>"
          "<body>\n<h1>Overlay grids adapted to a geometry (pillowref adapt)</h1>\n"
          "<p>Nested two-refinement toward the surface: each level two-refines, inside the previous level's "
          "uniform elements, the cells the surface passes within (README &ldquo;Adapting an overlay grid&rdquo;).</p>\n"
          "<h2>A circle, three levels</h2>\n<ul>";
  for (const std::string& l : circle_levels) page << "<li>" << l << "</li>";
  page << "</ul>\n<img src=\"adapted-circle.svg\" alt=\"the adapted circle\">\n<h2>A sphere, two levels (cut y &lt; 6)</h2>\n<ul>";
  for (const std::string& l : level_lines(sphere.base.summary)) page << "<li>" << l << "</li>";
  page << "</ul>\n<img src=\"adapted-sphere.svg\" alt=\"the adapted sphere, cut away\">\n</body></html>\n";
  io::OutputFile html((dir / "adapted.html").string());
  html.stream() << page.str();
  io::commit_together({&html});
  return status;
}
}  // namespace

int run_demo(const std::string& dir, std::ostream& out) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  int status = 0;
  auto one = [&](const std::string& shape, int dimension) {
    RefineRequest q;
    q.shape = shape;
    q.output = (fs::path(dir) / (shape + ".vtu")).string();
    q.summary = (fs::path(dir) / (shape + ".json")).string();
    out << "== " << shape << " (Alternative D) -> " << q.output << "\n";
    status = std::max(status, dimension == 2 ? run_refine<2>(q, out, std::cerr) : run_refine<3>(q, out, std::cerr));
  };
  for (const auto& s : named_shapes<2>()) one(s.name, 2);
  for (const auto& s : named_shapes<3>()) one(s.name, 3);
  out << "\n== pillowref check: each 3D mesh against its grid and selection, as someone else's mesh would be checked\n";
  for (const auto& s : named_shapes<3>()) {
    CheckRequest c;
    c.mesh = (fs::path(dir) / (s.name + ".vtu")).string();
    c.region.shape = s.name;
    c.json = (fs::path(dir) / (s.name + "-check.json")).string();
    const check::MeshCheckReport r = check_report(c);
    if (!r.ok()) status = std::max(status, 3);
    out << c.mesh << ": " << check_summary(r) << "\n";
  }
  RefineRequest steps;
  steps.shape = "example-2d";
  out << "== example-2d step by step -> " << dir << "/demo2d/\n";
  status = std::max(status, run_demo2d(steps, (fs::path(dir) / "demo2d").string(), out));
  status = std::max(status, adapted_grids(dir, out));
  out << "\nwrote meshes, JSON summaries and check reports to " << dir << "/; open " << dir
      << "/demo2d/index.html to step through the 2D algorithm and " << dir
      << "/adapted.html for the overlay grids adapted to a circle and a sphere\n";
  return status;
}

}  // namespace pillow::app
