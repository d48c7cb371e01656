/// @file main.cpp
/// `pillowref`: the command line (CLI11). Subcommands: refine, check, diff, suite, quality, table, demo, demo2d,
/// render.
/// A --grid of two extents (or a 2D --shape) runs the quad front end
/// (src2d/), three the hex front end (src3d/).

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../io/printable.hpp"
#include "adapt_command.hpp"
#include "check_command.hpp"
#include "demo_command.hpp"
#include "diff_command.hpp"
#include "front_ends.hpp"
#include "quality_command.hpp"
#include "refine_command.hpp"
#include "suite_command.hpp"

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
  return dimension_of(q) == 2 ? pillow::app::run_refine<2>(q, std::cout, std::cerr) : pillow::app::run_refine<3>(q, std::cout, std::cerr);
}

/// An option whose value is one of the names of an enum: CLI11 checks it
/// against `names` (its message names the choices), then `parse` turns the
/// name into the value, once.
template <class E, class Parse>
CLI::Option* add_choice(CLI::App* cmd, const std::string& flag, E& target, Parse parse,
                        const std::vector<std::string>& names, const std::string& help,
                        const std::string& shown_default = "") {
  CLI::Option* o = cmd->add_option_function<std::string>(
                          flag, [&target, parse](const std::string& s) { target = *parse(s); }, help)
                       ->check(CLI::IsMember(names));
  if (!shown_default.empty()) o->default_str(shown_default);
  return o;
}

/// --grid NxM[xK], turned into extents as it is parsed.
void add_grid_option(CLI::App* cmd, std::vector<int>& extents, const std::string& help) {
  cmd->add_option_function<std::string>(
      "--grid", [&extents](const std::string& s) { extents = pillow::app::parse_grid_extents(s); }, help);
}

/// The options that say which grid and which cells: shared by refine and demo2d.
void add_region_options(CLI::App* cmd, RefineRequest& q) {
  add_grid_option(cmd, q.grid, "cells per axis, e.g. 12x12x12 (two extents: 2D)");
  cmd->add_option("--select", q.select, "box:a:b,c:d[,e:f] (half-open cell ranges) or sphere:cx,cy[,cz],r; repeatable");
  cmd->add_option("--unselect", q.unselect, "remove a box or sphere from the selection; repeatable");
  cmd->add_option(
      "--shape", q.shape,
      "a built-in region: cube, stair, tripod, chopped-odd, chopped-even, test-a, test-b, fig-1-3, fig-1-4, fig-1-5, "
      "example-2d");
  add_choice(
      cmd, "--alternative", q.alternative, [](const std::string& s) { return pillow::parse_alternative(s); },
      {"A", "B", "C", "D", "a", "b", "c", "d"}, "A, B, C or D (thesis §3.1)", "D");
}

/// A subcommand: its parser and what to run once it parsed.
struct Command {
  CLI::App* cli;
  std::function<int()> run;
};

/// Every request the command line can build; the subcommands fill one each.
struct Requests {
  RefineRequest refine, demo2d;
  std::string demo2d_dir, demo_dir = "pillowref-demo";
  pillow::app::QualityRequest quality;
  pillow::app::CheckRequest check;
  pillow::app::DiffRequest diff;
  pillow::app::SuiteRequest suite;
  RefineRequest compare;  ///< only its smoothing options
  pillow::app::AdaptRequest adapt;
  pillow::app::RenderRequest render;
};

/// The smoothing options of refine and adapt.
void add_smoothing_options(CLI::App* cmd, RefineRequest& q) {
  add_choice(
      cmd, "--smooth", q.smooth, [](const std::string& s) { return pillow::parse_smooth_method(s); },
      pillow::smooth_method_names(), "none, laplace or optimize (after refinement; README \"Smoothing\")", "optimize");
  add_choice(
      cmd, "--smooth-scope", q.smooth_scope, [](const std::string& s) { return pillow::parse_smooth_scope(s); },
      pillow::smooth_scope_names(),
      "created (refinement's nodes) or all; default: created for laplace, all for optimize");
  add_choice(
      cmd, "--smooth-objective", q.smooth_objective,
      [](const std::string& s) { return pillow::parse_smooth_objective(s); }, pillow::smooth_objective_names(),
      "optimize: min-sj (maximise the minimum scaled Jacobian), mean-ratio or condition (condition number)", "min-sj");
  cmd->add_option("--smooth-iterations", q.smooth_iterations, "sweeps over the movable nodes at most")
      ->capture_default_str();
  cmd->add_option("--smooth-tolerance", q.smooth_tolerance,
                  "laplace: stop when no node moved more than this times the mean edge length; optimize: when "
                  "neither the minimum scaled Jacobian nor the mean of the worst 1 % rose by this over 3 sweeps")
      ->capture_default_str();
  cmd->add_option("--threads", q.threads,
                  "threads for optimize's sweeps, 0: every core; the output is the same, bit for bit, for every "
                  "count (README \"Threads\")")
      ->capture_default_str();
}

/// The outputs of refine and adapt.
void add_output_options(CLI::App* cmd, RefineRequest& q) {
  cmd->add_option("-o,--output", q.output,
                  "output mesh: .vtu, .vtk, .msh (Gmsh 4.1), .inp (Abaqus) or .exo (Exodus II)");
  cmd->add_flag("--binary", q.binary, "binary VTK data (.vtk: big-endian blocks; .vtu: raw appended data, 32-bit ids)");
  cmd->add_flag("--zlib", q.zlib, "binary .vtu with each array zlib-compressed (smaller, slower to write)");
  cmd->add_option("--summary", q.summary, "write the summary as JSON");
  cmd->add_flag("-q,--quiet", q.quiet, "do not print the summary table");
  cmd->add_option("--max-memory", q.max_memory,
                  "refuse a run estimated to need more, e.g. 4G (default: the memory available; README \"Memory\")");
}

Command refine_command(CLI::App& app, Requests& r) {
  RefineRequest& q = r.refine;
  auto* cmd = app.add_subcommand("refine", "refine a structured grid on a selected region (Ω_URZ)");
  add_region_options(cmd, q);
  cmd->add_option("--nodes", q.nodes_file,
                  "node coordinates, one 'x y [z]' a line, axis 1 fastest (default: unit spacing)");
  cmd->add_option("--select-file", q.select_files, "file of cells, one 'i j [k]' a line; repeatable");
  cmd->add_option("--level", q.levels,
                  "L:SPEC adds SPEC (box or sphere, as --select) to level L's region, L >= 2, nested in level L-1's: "
                  "index ranges in level L's cells (level 1's x 2^(L-1)), spheres in physical coordinates; level L+1 "
                  "keeps D+1 of its cells (D+2 under Alternative C) from the outside of level L's region (README "
                  "\"Nested levels\"); repeatable");
  cmd->add_option_function<std::string>(
      "--axes",
      [&q](const std::string& axes) {
        for (const auto& a : pillow::app::split(axes, ','))
          q.axes.push_back(static_cast<int>(pillow::app::parse_integer(a, "--axes " + axes)));
      },
      "pass axes in order, e.g. 1,2,3 (one axis: refine along it only)");
  cmd->add_option("--refinement", q.refinement,
                  "2: two-refinement (2^D elements per selected cell); 3: three-refinement by sheet insertion (3^D)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  cmd->add_option("--pair-offset", q.pair_offset, "0: slice pairs {0,1},{2,3},... from the origin; 1: {0},{1,2},...")
      ->capture_default_str();
  cmd->add_flag("--whole-cell", q.whole_cell, "gather shrink sets from whole original cells (SPEC §2 option)");
  add_choice(
      cmd, "--saddle-repair", q.saddle_repair, [](const std::string& s) { return std::optional<bool>(s == "on"); },
      {"on", "off"}, "on or off", "on");
  add_choice(
      cmd, "--final-repair", q.final_repair, [](const std::string& s) { return std::optional<bool>(s == "on"); },
      {"on", "off"},
      "on: after the last pass, one more repair of the elements still below a scaled Jacobian of 0.5, then the "
      "created nodes around the worst elements moved together (README \"Regions away from the thesis's shapes\"); "
      "off: as the pillows left them",
      "on");
  cmd->add_flag("--whole-grid", q.whole_grid,
                "materialise every cell of the grid instead of a window around the selection (the same mesh and "
                "summary, slower on a large grid; README \"Work proportional to the region\")");
  add_smoothing_options(cmd, q);
  cmd->add_flag("--metrics", q.metrics,
                "print every quality metric (min, mean, max, histogram) and write them as cell data");
  add_output_options(cmd, q);
  return {cmd, [&q] { return refine(q); }};
}

Command adapt_command(CLI::App& app, Requests& r) {
  pillow::app::AdaptRequest& q = r.adapt;
  auto* cmd = app.add_subcommand(
      "adapt", "adapt an overlay grid to a geometry: nested two-refinement toward its surface (README \"Adapting an overlay grid\")");
  add_grid_option(cmd, q.base.grid, "cells per axis, e.g. 16x16x16 (two extents: 2D)");
  cmd->add_option("--nodes", q.base.nodes_file, "node coordinates, as refine takes them (default: unit spacing)");
  cmd->add_option("--geometry", q.geometry,
                  "sphere:cx,cy,cz,r, torus:cx,cy,cz,R,r (axis z), box:x0,x1,y0,y1,z0,z1, FILE.stl or FILE.obj; 2D: "
                  "circle:cx,cy,r or box:x0,x1,y0,y1; repeatable (their union)")
      ->required();
  cmd->add_option("--levels", q.levels, "levels of two-refinement toward the surface (2^levels per direction at it)")
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--keep", [&q](const std::string& k) { q.keep_inside = k == "inside"; },
         "all (the adapted grid) or inside (the elements whose centroid is inside: a stair-stepped mesh of the solid)")
      ->check(CLI::IsMember({"all", "inside"}))
      ->default_str("all");
  add_choice(
      cmd, "--alternative", q.base.alternative, [](const std::string& s) { return pillow::parse_alternative(s); },
      {"A", "B", "C", "D", "a", "b", "c", "d"}, "A, B, C or D (thesis §3.1)", "D");
  add_smoothing_options(cmd, q.base);
  add_output_options(cmd, q.base);
  return {cmd, [&q] {
            if (q.base.grid.empty()) throw std::invalid_argument("adapt: give --grid, e.g. --grid 16x16x16");
            return q.base.grid.size() == 2 ? pillow::app::run_adapt<2>(q, std::cout, std::cerr)
                                           : pillow::app::run_adapt<3>(q, std::cout, std::cerr);
          }};
}

/// --max-memory and --allow-special-files of the commands that read a mesh file.
void add_reading_options(CLI::App* cmd, std::string& max_memory, bool& allow_special_files) {
  cmd->add_option("--max-memory", max_memory,
                  "refuse a file estimated to need more, e.g. 4G (default: the memory available)");
  cmd->add_flag("--allow-special-files", allow_special_files,
                "also read a FIFO or device (normally refused: it may never end)");
}

Command quality_command(CLI::App& app, Requests& r) {
  auto& q = r.quality;
  auto* cmd = app.add_subcommand("quality", "every quality metric of a quad or hex mesh (.vtk, .vtu or .msh)");
  cmd->add_option("MESH", q.mesh, "the mesh to measure")->required();
  cmd->add_option("-o,--output", q.output,
                  "write the mesh back with the metrics as cell data (.vtu, .vtk, .msh, .inp, .exo)");
  cmd->add_option("--json", q.json, "write the report as JSON");
  add_reading_options(cmd, q.max_memory, q.allow_special_files);
  return {cmd, [&q] { return pillow::app::run_quality(q, std::cout); }};
}

Command check_command(CLI::App& app, Requests& r) {
  auto& q = r.check;
  auto* cmd = app.add_subcommand("check",
                                 "check a refined quad or hex mesh from any program: conformity, hanging nodes, "
                                 "inverted corners, volume, boundary, elements per selected cell");
  cmd->add_option("MESH", q.mesh, "the refined mesh (.vtk, .vtu or .msh)")->required();
  add_grid_option(cmd, q.region.grid, "the original structured grid, cells per axis, e.g. 12x12x12");
  cmd->add_option("--shape", q.region.shape,
                  "the original grid and selection of a built-in region (as refine --shape)");
  cmd->add_option("--nodes", q.region.nodes_file, "node coordinates of the original grid (as refine --nodes)");
  cmd->add_option("--original", q.original, "the original mesh as a file instead of --grid");
  cmd->add_option("--select", q.region.select,
                  "the selected cells: box:/sphere: with --grid; cells:0-4,9 or sphere: with --original; repeatable");
  cmd->add_option("--unselect", q.region.unselect, "remove cells from the selection; repeatable");
  cmd->add_option("--select-file", q.region.select_files,
                  "file of selected cells ('i j [k]' with --grid, one position with --original)");
  cmd->add_option("--expect", q.expect, "2: two-refinement (2^D elements per selected cell), 3: three-refinement (3^D)")
      ->capture_default_str();
  cmd->add_option("--tolerance", q.options.tolerance, "length tolerance, relative to the median edge length")
      ->capture_default_str();
  cmd->add_option("--volume-tolerance", q.options.volume_tolerance, "relative tolerance of the total volume")
      ->capture_default_str();
  cmd->add_option("--list", q.listed, "violations printed (the JSON report has all)")->capture_default_str();
  cmd->add_option("--json", q.json, "write the report as JSON, one entry per violation");
  add_reading_options(cmd, q.max_memory, q.allow_special_files);
  return {cmd, [&q] { return pillow::app::run_check(q, std::cout); }};
}

Command diff_command(CLI::App& app, Requests& r) {
  auto& q = r.diff;
  auto* cmd = app.add_subcommand(
      "diff",
      "compare another implementation's refinement with the reference, original cell by original cell: element "
      "counts and local patterns, decided from geometry (runs check on both first)");
  cmd->add_option("THEIRS", q.theirs, "the mesh to judge (.vtk, .vtu or .msh)")->required();
  cmd->add_option("REFERENCE", q.reference, "the reference refinement (default with --case: the case's reference.vtu)");
  cmd->add_option("--case", q.case_dir, "a case folder of a conformance kit (pillowref suite): grid, cells, reference");
  add_grid_option(cmd, q.region.grid, "the original structured grid, cells per axis (instead of --case)");
  cmd->add_option("--shape", q.region.shape, "the original grid and selection of a built-in region");
  cmd->add_option("--nodes", q.region.nodes_file, "node coordinates of the original grid (as refine --nodes)");
  cmd->add_option("--select", q.region.select, "the selected cells, as refine takes them; repeatable");
  cmd->add_option("--unselect", q.region.unselect, "remove cells from the selection; repeatable");
  cmd->add_option("--select-file", q.region.select_files, "file of selected cells, one 'i j [k]' a line");
  cmd->add_option("--expect", q.region.refinement,
                  "2: a two-refinement (2^D per selected cell), 3: a three-refinement (3^D); --case reads it")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  add_choice(
      cmd, "--by", q.by,
      [](const std::string& s) {
        return std::optional(s == "centroid" ? pillow::check::CellAssignment::Centroid
                                             : pillow::check::CellAssignment::OriginalCell);
      },
      {"centroid", "original_cell"},
      "give elements to original cells by centroid (any mesh) or by the cell data original_cell of both files",
      "centroid");
  cmd->add_option("--tolerance", q.options.tolerance, "length tolerance of the checks, relative to the median edge")
      ->capture_default_str();
  cmd->add_option("--list", q.listed, "differing cells and violations printed (the JSON report has all)")
      ->capture_default_str();
  cmd->add_option("--json", q.json, "write the report as JSON");
  add_reading_options(cmd, q.max_memory, q.allow_special_files);
  return {cmd, [&q] { return pillow::app::run_diff(q, std::cout); }};
}

Command suite_command(CLI::App& app, Requests& r) {
  auto& q = r.suite;
  q.version = PILLOW_VERSION;
  auto* cmd = app.add_subcommand(
      "suite", "write the conformance kit: cases with their input, reference mesh and answers (README \"Conformance kit\")");
  cmd->add_option("-o,--output", q.dir, "the kit's folder (absent, empty, or an earlier kit, which is replaced)")
      ->required();
  cmd->add_option_function<std::string>(
      "--dimension",
      [&q](const std::string& s) { q.dimension = s == "both" ? 0 : s == "2" ? 2 : 3; },
      "2, 3 or both (default)")
      ->check(CLI::IsMember({"2", "3", "both"}));
  cmd->add_option("--level", q.level, "smoke (a few small cases) or full (every case)")
      ->check(CLI::IsMember({"smoke", "full"}))
      ->capture_default_str();
  return {cmd, [&q] { return pillow::app::run_suite(q, std::cout); }};
}

Command demo2d_command(CLI::App& app, Requests& r) {
  auto* cmd = app.add_subcommand(
      "demo2d", "the 2D algorithm step by step: one SVG per step and an index.html to step through them");
  add_region_options(cmd, r.demo2d);  // a 2D grid or shape; example-2d when nothing is selected
  cmd->add_option("-o,--output", r.demo2d_dir, "folder for the pictures and index.html")->required();
  return {cmd, [&r] {
            RefineRequest& q = r.demo2d;
            if (q.grid.size() != 0 && q.grid.size() != 2)
              throw std::invalid_argument("demo2d: --grid needs two extents (a 2D grid)");
            if (q.shape.empty() && q.select.empty()) q.shape = "example-2d";
            return pillow::app::run_demo2d(q, r.demo2d_dir, std::cout);
          }};
}

Command render_command(CLI::App& app, Requests& r) {
  auto& q = r.render;
  auto* cmd = app.add_subcommand("render", "a 3D cut-away picture (SVG) of a hex mesh, painter's algorithm");
  cmd->add_option("MESH", q.mesh, "the mesh (.vtu, .vtk or .msh)")->required();
  cmd->add_option("-o,--output", q.output, "the SVG to write")->required();
  cmd->add_option("--cut", q.cut, "keep the elements whose centroid satisfies e.g. x<6 or z>2.5");
  cmd->add_option("--color", q.colour,
                  "quality (scaled Jacobian), zone (Ω_URZ, transition, original) or level (nested levels: refine "
                  "--level, adapt)")
      ->check(CLI::IsMember({"quality", "zone", "level"}))
      ->capture_default_str();
  cmd->add_option("--png", q.png, "also write a PNG through rsvg-convert, when it is installed");
  add_reading_options(cmd, q.max_memory, q.allow_special_files);
  return {cmd, [&q] { return pillow::app::run_render(q, std::cout); }};
}

Command table_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "table", "thesis Table 3-1 beside our counts and minimum scaled Jacobians before and after smoothing");
  return {cmd, [] { return pillow::app::run_table(std::cout); }};
}

Command compare_command(CLI::App& app, Requests& r) {
  auto* cmd = app.add_subcommand("compare",
                                 "thesis Table 4-1: two-refinement against three-refinement on the Table 3-1 shapes "
                                 "and test models A and B (--shape test-a, test-b)");
  add_choice(
      cmd, "--smooth", r.compare.smooth, [](const std::string& s) { return pillow::parse_smooth_method(s); },
      pillow::smooth_method_names(), "the smoother after each refinement (as refine's --smooth)", "optimize");
  return {cmd, [&r] { return pillow::app::run_compare(pillow::app::smooth_options(r.compare), std::cout); }};
}

Command demo_command(CLI::App& app, Requests& r) {
  auto* cmd =
      app.add_subcommand("demo", "refine the thesis's 2D figures and 3D shapes into a folder, printing the summaries");
  cmd->add_option("-o,--output", r.demo_dir, "folder for the meshes and summaries")->capture_default_str();
  return {cmd, [&r] { return pillow::app::run_demo(r.demo_dir, std::cout); }};
}

/// Run f; every failure is one printable line on stderr and exit status 1.
template <class F>
int reporting_errors(F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    std::cerr << "pillowref: error: out of memory (see --max-memory and README \"Memory\")\n";
  } catch (const std::exception& e) {
    std::cerr << "pillowref: error: " << pillow::io::printable(e.what()) << "\n";
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pillowref: conformal two-refinement by pillowing of structured quad and hex grids (Malone, BYU)"};
  app.set_version_flag("--version", std::string("pillowref ") + PILLOW_VERSION + " (" + PILLOW_BUILD + " build)");
  app.require_subcommand(1);
  Requests r;
  const std::vector<Command> commands{refine_command(app, r), adapt_command(app, r), quality_command(app, r), check_command(app, r),
                                      diff_command(app, r),   suite_command(app, r),   table_command(app),
                                      compare_command(app, r), demo2d_command(app, r), render_command(app, r),
                                      demo_command(app, r)};
  int parsed = 0;
  const int status = reporting_errors([&] {
    try {
      app.parse(argc, argv);
      parsed = 1;
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
      // A wrong option is bad input like any other: one line, exit status 1.
      std::cerr << "pillowref: error: " << pillow::io::printable(e.what()) << " (pillowref --help lists the options)\n";
      return 1;
    }
    return 0;
  });
  if (!parsed) return status;
  for (const Command& c : commands)
    if (c.cli->parsed()) return reporting_errors(c.run);
  return 0;
}
