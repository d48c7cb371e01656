/// @file demo_command.cpp
/// `pillowref demo` (demo_command.hpp).

#include "demo_command.hpp"

#include <filesystem>
#include <iostream>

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
  out << "\nwrote meshes, JSON summaries and check reports to " << dir << "/; open " << dir
      << "/demo2d/index.html to step through the 2D algorithm\n";
  return status;
}

}  // namespace pillow::app
