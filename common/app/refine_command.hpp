#pragma once
/// @file refine_command.hpp
/// `pillowref refine`: from a grid and a selection to a refined mesh on disk
/// and a summary. Generic in D; the front ends in src2d/ and src3d/
/// instantiate it.

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../check/claims.hpp"
#include "../check/input_grid.hpp"
#include "../io/atomic_file.hpp"
#include "../io/vtk_writer.hpp"
#include "../summary.hpp"
#include "../two_refinement.hpp"
#include "named_shapes.hpp"
#include "selection_spec.hpp"

namespace pillow::app {

/// Everything `refine` was asked for, as parsed from the command line.
struct RefineRequest {
  std::vector<int> grid;  ///< extents; empty: take the shape's grid
  std::string nodes_file;
  std::vector<std::string> select, unselect, select_files;
  std::string shape;
  std::string alternative = "D";
  std::vector<int> axes;  ///< 1-based as typed
  int pair_offset = 0;
  bool whole_cell = false;
  bool saddle_repair = true;
  std::string output;
  std::string summary;
  bool quiet = false;
};

/// Build the grid and Ω_URZ of a request.
template <int D>
std::pair<StructuredGrid<D>, UniformRefinementZone<D>> build_problem(const RefineRequest& q) {
  std::optional<Shape<D>> shape;
  if (!q.shape.empty()) {
    std::string names;
    for (const auto& s : named_shapes<D>()) {
      names += (names.empty() ? "" : ", ") + s.name;
      if (s.name == q.shape) shape = s;
    }
    if (!shape) throw std::invalid_argument("--shape " + q.shape + ": no such " + std::to_string(D) + "D shape (known: " + names + ")");
  }
  Index<D> ext{};
  if (!q.grid.empty()) {
    for (int d = 0; d < D; ++d) ext[d] = q.grid[d];
  } else if (shape) {
    ext = shape->grid;
  } else {
    throw std::invalid_argument("refine: give --grid (e.g. --grid 12x12x12) or --shape");
  }
  if (shape)
    for (const auto& b : shape->boxes)
      for (int d = 0; d < D; ++d)
        if (b.hi[d] > ext[d]) throw std::invalid_argument("--shape " + q.shape + " needs a grid of at least " + std::to_string(shape->grid[d]) + " cells on axis " + std::to_string(d + 1));
  StructuredGrid<D> grid = q.nodes_file.empty() ? StructuredGrid<D>(ext) : [&] {
    StructuredGrid<D> g0(ext);
    return StructuredGrid<D>(ext, read_node_file<D>(q.nodes_file, g0.node_count()));
  }();
  if (!q.nodes_file.empty()) {
    const check::Report r = check::positively_oriented(grid);
    if (!r.ok) throw std::invalid_argument(q.nodes_file + ": " + r.first);
  }
  UniformRefinementZone<D> zone(ext);
  if (shape)
    for (const auto& b : shape->boxes) zone.set_box(b.lo, b.hi, b.select);
  for (const auto& s : q.select) apply_selection(s, true, grid, zone);
  for (const auto& f : q.select_files) apply_cell_file(f, grid, zone);
  for (const auto& s : q.unselect) apply_selection(s, false, grid, zone);
  if (zone.empty()) throw std::invalid_argument("refine: the selection is empty (no cell of the grid is selected)");
  return {std::move(grid), std::move(zone)};
}

template <int D>
RefinementOptions refinement_options(const RefineRequest& q) {
  RefinementOptions o;
  const auto alt = parse_alternative(q.alternative);
  if (!alt) throw std::invalid_argument("--alternative " + q.alternative + ": expected A, B, C or D");
  o.alternative = *alt;
  for (int a : q.axes) o.axes.push_back(a - 1);
  o.pair_offset = q.pair_offset;
  o.selection = q.whole_cell ? ShrinkSetSelection::WholeCell : ShrinkSetSelection::Element;
  o.saddle_repair = q.saddle_repair;
  pass_axes<D>(o);  // validates
  return o;
}

/// Run `refine` for dimension D. Writes nothing unless everything succeeded.
/// @return process exit status: 0 when every claim of the register holds
///         (check/claims.hpp), 3 otherwise.
template <int D>
int run_refine(const RefineRequest& q, std::ostream& out) {
  auto [grid, zone] = build_problem<D>(q);
  const RefinementOptions opt = refinement_options<D>(q);
  const check::CheckedRefinement<D> checked = check::refine_and_check(grid, zone, opt);
  const RefinementResult<D>& r = checked.result;
  Summary s = summarize(r, zone, opt.alternative);
  s.claims = checked.reports;
  if (!q.output.empty()) io::write_vtk(q.output, r.mesh, io::cell_fields(r.mesh, zone));
  if (!q.summary.empty()) io::write_file_atomically(q.summary, to_json(s).dump(2) + "\n");
  if (!q.quiet) out << to_table(s);
  return checked.ok() ? 0 : 3;
}

}  // namespace pillow::app
