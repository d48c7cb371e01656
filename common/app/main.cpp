/// @file main.cpp
/// `pillowref`: the command line (CLI11). Subcommands: refine, check, quality, table, demo, demo2d, render.
/// A --grid of two extents (or a 2D --shape) runs the quad front end
/// (src2d/), three the hex front end (src3d/).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "../io/printable.hpp"
#include "check_command.hpp"
#include "demo_command.hpp"
#include "front_ends.hpp"
#include "quality_command.hpp"
#include "refine_command.hpp"

namespace {

using pillow::app::RefineRequest;

/// Dimension of a request: from --grid, else from the shape's name.
int dimension_of(const RefineRequest& q) {
  if (!q.grid.empty()) return static_cast<int>(q.grid.size());
  for (const auto& s : pillow::app::named_shapes<2>())
    if (s.name == q.shape) return 2;
  return 3;
}

int refine(const RefineRequest& q) {
  return dimension_of(q) == 2 ? pillow::app::run_refine<2>(q, std::cout) : pillow::app::run_refine<3>(q, std::cout);
}

/// An option whose value is one of the names of an enum: CLI11 checks it
/// against `names` (its message names the choices), then `parse` turns the
/// name into the value, once.
template <class E, class Parse>
CLI::Option* add_choice(CLI::App* cmd, const std::string& flag, E& target, Parse parse, const std::vector<std::string>& names, const std::string& help,
                        const std::string& shown_default = "") {
  CLI::Option* o = cmd->add_option_function<std::string>(flag, [&target, parse](const std::string& s) { target = *parse(s); }, help)->check(CLI::IsMember(names));
  if (!shown_default.empty()) o->default_str(shown_default);
  return o;
}

/// The options that say which grid and which cells: shared by refine and demo2d.
void add_region_options(CLI::App* cmd, RefineRequest& q, std::string& grid) {
  cmd->add_option("--grid", grid, "cells per axis, e.g. 12x12x12 (two extents: 2D)");
  cmd->add_option("--select", q.select, "box:a:b,c:d[,e:f] (half-open cell ranges) or sphere:cx,cy[,cz],r; repeatable");
  cmd->add_option("--unselect", q.unselect, "remove a box or sphere from the selection; repeatable");
  cmd->add_option("--shape", q.shape, "a built-in region: cube, stair, tripod, chopped-odd, chopped-even, fig-1-3, fig-1-4, fig-1-5, example-2d");
  add_choice(cmd, "--alternative", q.alternative, [](const std::string& s) { return pillow::parse_alternative(s); }, {"A", "B", "C", "D", "a", "b", "c", "d"},
             "A, B, C or D (thesis §3.1)", "D");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pillowref: conformal two-refinement by pillowing of structured quad and hex grids (Malone, BYU)"};
  app.set_version_flag("--version", std::string("pillowref ") + PILLOW_VERSION + " (" + PILLOW_BUILD + " build)");
  app.require_subcommand(1);

  RefineRequest q;
  std::string grid, axes;
  auto* refine_cmd = app.add_subcommand("refine", "refine a structured grid on a selected region (Ω_URZ)");
  add_region_options(refine_cmd, q, grid);
  refine_cmd->add_option("--nodes", q.nodes_file, "node coordinates, one 'x y [z]' a line, axis 1 fastest (default: unit spacing)");
  refine_cmd->add_option("--select-file", q.select_files, "file of cells, one 'i j [k]' a line; repeatable");
  refine_cmd->add_option("--axes", axes, "pass axes in order, e.g. 1,2,3 (one axis: 1-to-2 refinement)");
  refine_cmd->add_option("--pair-offset", q.pair_offset, "0: slice pairs {0,1},{2,3},... from the origin; 1: {0},{1,2},...")->capture_default_str();
  refine_cmd->add_flag("--whole-cell", q.whole_cell, "gather shrink sets from whole original cells (SPEC §2 option)");
  add_choice(refine_cmd, "--saddle-repair", q.saddle_repair, [](const std::string& s) { return std::optional<bool>(s == "on"); }, {"on", "off"},
             "on or off", "on");
  add_choice(refine_cmd, "--smooth", q.smooth, [](const std::string& s) { return pillow::parse_smooth_method(s); }, pillow::smooth_method_names(),
             "none, laplace or optimize (after refinement; README \"Smoothing\")", "optimize");
  add_choice(refine_cmd, "--smooth-scope", q.smooth_scope, [](const std::string& s) { return pillow::parse_smooth_scope(s); }, pillow::smooth_scope_names(),
             "created (refinement's nodes) or all; default: created for laplace, all for optimize");
  add_choice(refine_cmd, "--smooth-objective", q.smooth_objective, [](const std::string& s) { return pillow::parse_smooth_objective(s); },
             pillow::smooth_objective_names(), "optimize: min-sj (maximise the minimum scaled Jacobian) or mean-ratio", "min-sj");
  refine_cmd->add_option("--smooth-iterations", q.smooth_iterations, "sweeps over the movable nodes at most")->capture_default_str();
  refine_cmd->add_option("--smooth-tolerance", q.smooth_tolerance, "laplace: stop when no node moved more than this times the mean edge length; optimize: when the minimum scaled Jacobian rose less than this over 3 sweeps")->capture_default_str();
  refine_cmd->add_flag("--metrics", q.metrics, "print every quality metric (min, mean, max, histogram) and write them as cell data");
  refine_cmd->add_option("-o,--output", q.output, "output mesh: .vtu, .vtk, .msh (Gmsh 4.1), .inp (Abaqus) or .exo (Exodus II)");
  refine_cmd->add_flag("--binary", q.binary, "binary VTK data (.vtk: big-endian blocks; .vtu: inline base64)");
  refine_cmd->add_option("--summary", q.summary, "write the summary as JSON");
  refine_cmd->add_flag("-q,--quiet", q.quiet, "do not print the summary table");
  refine_cmd->add_option("--max-memory", q.max_memory, "refuse a run estimated to need more, e.g. 4G (default: the memory available; README \"Memory\")");

  pillow::app::QualityRequest qq;
  auto* quality_cmd = app.add_subcommand("quality", "every quality metric of a quad or hex mesh (.vtk, .vtu or .msh)");
  quality_cmd->add_option("MESH", qq.mesh, "the mesh to measure")->required();
  quality_cmd->add_option("-o,--output", qq.output, "write the mesh back with the metrics as cell data (.vtu, .vtk, .msh, .inp, .exo)");
  quality_cmd->add_option("--json", qq.json, "write the report as JSON");
  quality_cmd->add_option("--max-memory", qq.max_memory, "refuse a file estimated to need more, e.g. 4G (default: the memory available)");
  quality_cmd->add_flag("--allow-special-files", qq.allow_special_files, "also read a FIFO or device (normally refused: it may never end)");

  pillow::app::CheckRequest cq;
  std::string cgrid;
  auto* check_cmd = app.add_subcommand("check", "check a refined quad or hex mesh from any program: conformity, hanging nodes, inverted corners, volume, boundary, elements per selected cell");
  check_cmd->add_option("MESH", cq.mesh, "the refined mesh (.vtk, .vtu or .msh)")->required();
  check_cmd->add_option("--grid", cgrid, "the original structured grid, cells per axis, e.g. 12x12x12");
  check_cmd->add_option("--shape", cq.region.shape, "the original grid and selection of a built-in region (as refine --shape)");
  check_cmd->add_option("--nodes", cq.region.nodes_file, "node coordinates of the original grid (as refine --nodes)");
  check_cmd->add_option("--original", cq.original, "the original mesh as a file instead of --grid");
  check_cmd->add_option("--select", cq.region.select, "the selected cells: box:/sphere: with --grid; cells:0-4,9 or sphere: with --original; repeatable");
  check_cmd->add_option("--unselect", cq.region.unselect, "remove cells from the selection; repeatable");
  check_cmd->add_option("--select-file", cq.region.select_files, "file of selected cells ('i j [k]' with --grid, one position with --original)");
  check_cmd->add_option("--expect", cq.expect, "2: two-refinement (2^D elements per selected cell), 3: three-refinement (3^D)")->capture_default_str();
  check_cmd->add_option("--tolerance", cq.options.tolerance, "length tolerance, relative to the mean edge length")->capture_default_str();
  check_cmd->add_option("--volume-tolerance", cq.options.volume_tolerance, "relative tolerance of the total volume")->capture_default_str();
  check_cmd->add_option("--list", cq.listed, "violations printed (the JSON report has all)")->capture_default_str();
  check_cmd->add_option("--json", cq.json, "write the report as JSON, one entry per violation");
  check_cmd->add_option("--max-memory", cq.max_memory, "refuse a file estimated to need more, e.g. 4G (default: the memory available)");
  check_cmd->add_flag("--allow-special-files", cq.allow_special_files, "also read a FIFO or device (normally refused: it may never end)");

  app.add_subcommand("table", "thesis Table 3-1 beside our counts and minimum scaled Jacobians before and after smoothing");
  RefineRequest dq;
  std::string dgrid, demo2d_dir;
  auto* demo2d_cmd = app.add_subcommand("demo2d", "the 2D algorithm step by step: one SVG per step and an index.html to step through them");
  add_region_options(demo2d_cmd, dq, dgrid);  // a 2D grid or shape; example-2d when nothing is selected
  demo2d_cmd->add_option("-o,--output", demo2d_dir, "folder for the pictures and index.html")->required();

  pillow::app::RenderRequest rq;
  auto* render_cmd = app.add_subcommand("render", "a 3D cut-away picture (SVG) of a hex mesh, painter's algorithm");
  render_cmd->add_option("MESH", rq.mesh, "the mesh (.vtu, .vtk or .msh)")->required();
  render_cmd->add_option("-o,--output", rq.output, "the SVG to write")->required();
  render_cmd->add_option("--cut", rq.cut, "keep the elements whose centroid satisfies e.g. x<6 or z>2.5");
  render_cmd->add_option("--color", rq.colour, "quality (scaled Jacobian) or zone (Ω_URZ, transition, original)")
      ->check(CLI::IsMember({"quality", "zone"}))
      ->capture_default_str();
  render_cmd->add_option("--png", rq.png, "also write a PNG through rsvg-convert, when it is installed");
  render_cmd->add_option("--max-memory", rq.max_memory, "refuse a file estimated to need more, e.g. 4G (default: the memory available)");
  render_cmd->add_flag("--allow-special-files", rq.allow_special_files, "also read a FIFO or device (normally refused: it may never end)");

  std::string demo_dir = "pillowref-demo";
  auto* demo_cmd = app.add_subcommand("demo", "refine the thesis's 2D figures and 3D shapes into a folder, printing the summaries");
  demo_cmd->add_option("-o,--output", demo_dir, "folder for the meshes and summaries")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (app.got_subcommand("refine")) {
      if (!grid.empty()) q.grid = pillow::app::parse_grid_extents(grid);
      if (!axes.empty())
        for (const auto& a : pillow::app::split(axes, ',')) q.axes.push_back(static_cast<int>(pillow::app::parse_integer(a, "--axes " + axes)));
      return refine(q);
    }
    if (app.got_subcommand("demo2d")) {
      if (!dgrid.empty()) dq.grid = pillow::app::parse_grid_extents(dgrid);
      if (dq.grid.size() != 0 && dq.grid.size() != 2) throw std::invalid_argument("demo2d: --grid needs two extents (a 2D grid)");
      if (dq.shape.empty() && dq.select.empty()) dq.shape = "example-2d";
      return pillow::app::run_demo2d(dq, demo2d_dir, std::cout);
    }
    if (app.got_subcommand("render")) return pillow::app::run_render(rq, std::cout);
    if (app.got_subcommand("quality")) return pillow::app::run_quality(qq, std::cout);
    if (app.got_subcommand("check")) {
      if (!cgrid.empty()) cq.region.grid = pillow::app::parse_grid_extents(cgrid);
      return pillow::app::run_check(cq, std::cout);
    }
    if (app.got_subcommand("table")) return pillow::app::run_table(std::cout);
    if (app.got_subcommand("demo")) return pillow::app::run_demo(demo_dir, std::cout);
  } catch (const std::bad_alloc&) {
    std::cerr << "pillowref: error: out of memory (see --max-memory and README \"Memory\")\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pillowref: error: " << pillow::io::printable(e.what()) << "\n";
    return 1;
  }
  return 0;
}
