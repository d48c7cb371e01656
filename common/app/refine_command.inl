#pragma once
/// @file refine_command.inl
/// Bodies of refine_command.hpp: from a request to a refined mesh on disk.

#include "refine_command.hpp"

namespace pillow::app {

template <int D>
std::pair<StructuredGrid<D>, UniformRefinementZone<D>> build_problem(const RefineRequest& q, bool require_selection) {
  std::optional<Shape<D>> shape;
  if (!q.shape.empty()) {
    std::string names;
    for (const auto& s : named_shapes<D>()) {
      names += (names.empty() ? "" : ", ") + s.name;
      if (s.name == q.shape) shape = s;
    }
    if (!shape)
      throw std::invalid_argument("--shape " + q.shape + ": no such " + std::to_string(D) + "D shape (known: " + names +
                                  ")");
  }
  Index<D> ext{};
  if (!q.grid.empty()) {
    if (static_cast<int>(q.grid.size()) != D)
      throw std::invalid_argument("--grid has " + std::to_string(q.grid.size()) + " extents, the mesh is " +
                                  std::to_string(D) + "D");
    for (int d = 0; d < D; ++d) ext[d] = q.grid[d];
  } else if (shape) {
    ext = shape->grid;
  } else {
    throw std::invalid_argument("refine: give --grid (e.g. --grid 12x12x12) or --shape");
  }
  if (shape)
    for (const auto& b : shape->boxes)
      for (int d = 0; d < D; ++d)
        if (b.hi[d] > ext[d])
          throw std::invalid_argument("--shape " + q.shape + " needs a grid of at least " +
                                      std::to_string(shape->grid[d]) + " cells on axis " + std::to_string(d + 1));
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
  if (require_selection && zone.empty())
    throw std::invalid_argument("refine: the selection is empty (no cell of the grid is selected)");
  return {std::move(grid), std::move(zone)};
}

template <int D>
RefinementOptions refinement_options(const RefineRequest& q) {
  RefinementOptions o;
  o.alternative = q.alternative;
  for (int a : q.axes) o.axes.push_back(a - 1);
  o.pair_offset = q.pair_offset;
  o.selection = q.whole_cell ? ShrinkSetSelection::WholeCell : ShrinkSetSelection::Element;
  o.saddle_repair = q.saddle_repair;
  o.placement.final_repair = q.final_repair;
  o.refinement = q.refinement;
  pass_axes<D>(o);  // validates
  return o;
}

template <int D>
Refined<D> refine_problem(std::shared_ptr<const StructuredGrid<D>> grid, const UniformRefinementZone<D>& zone,
                          const RefinementOptions& opt, const SmoothOptions& sopt, bool metrics, Materialise how,
                          const BeforeWindow<D>& before) {
  const bool smoothing = sopt.method != SmoothMethod::None;
  if (metrics || !smooths_on_window(sopt)) how = Materialise::WholeGrid;
  // The same problem on the whole grid, after a window that did not do: its limit checked first.
  auto on_whole_grid = [&] {
    if (before) before(CellWindow<D>::whole(grid->extents()));
    return refine_problem<D>(grid, zone, opt, sopt, metrics, Materialise::WholeGrid, before);
  };
  Refined<D> out{
      in_phase("refining", [&] { return check::refine_and_check<D>(grid, zone, opt, {}, !smoothing, how, before); }),
      {},
      {},
      false};
  Mesh<D>& mesh = out.checked.result.mesh;
  Summary& s = out.summary;
  s = in_phase("summarising", [&] { return summarize(out.checked.result, zone, opt.alternative, &out.checked.reports); });
  s.claims = out.checked.reports;
  out.ok = out.checked.ok();
  if (sopt.method != SmoothMethod::None) {
    in_phase("smoothing", [&] {
      const std::vector<Point<D>> before = mesh.points();
      s.smoothing = smooth(mesh, sopt);
      if (!s.smoothing->window_held) return;
      for (check::Report rep : {check::smoothing_preserved(before, mesh), check::positive_jacobians(mesh)}) {
        if (rep.claim == check::Claim::PositiveJacobians) rep.claim = check::Claim::PositiveJacobiansAfterSmoothing;
        out.ok = out.ok && rep.ok;
        s.claims.push_back(rep);
      }
    });
    // Smoothing reached within a cell of a window side: the whole grid's smoothing might differ there.
    if (!s.smoothing->window_held) return on_whole_grid();
    in_phase("checking the mesh as pillowref check would", [&] {
      s.claims.push_back(
          check::external_check_claim(
              check::check_refinement(mesh, zone, refines_every_axis<D>(opt), opt.refinement)));
      out.ok = out.ok && s.claims.back().ok;
    });
    // A claim failed after smoothing on a window: again on the whole grid, so that its report names the whole
    // grid's elements and nodes (as refine_and_check does for the refinement's claims).
    if (!out.ok && !mesh.window().is_whole(grid->extents())) return on_whole_grid();
  }
  if (mesh.window().is_whole(grid->extents()))
    out.fields = in_phase("computing the cell data", [&] { return io::cell_fields(mesh, zone); });
  if (metrics) {
    in_phase("measuring quality", [&] {
      std::vector<CornerPoints<D>> corners;
      for (ElementId e = 0; e < mesh.element_count(); ++e) corners.push_back(corner_points(mesh, e));
      QualityReport qr = quality_report<D>(corners);
      for (std::size_t k = 0; k < all_metrics.size(); ++k)
        if (all_metrics[k] != Metric::ScaledJacobian)
          out.fields.push_back({std::string(metric_name(all_metrics[k])), false, qr.values[k]});
      qr.values.clear();
      s.quality = std::move(qr);
    });
  }
  return out;
}

template <int D>
WholeMesh<D> put_back(Refined<D>& r, const UniformRefinementZone<D>& zone, const RefinementOptions& opt) {
  const Mesh<D>& mesh = r.checked.result.mesh;
  WholeMesh<D> whole = in_phase("putting back the cells beyond the window", [&] { return whole_mesh(mesh); });
  r.fields = in_phase("computing the cell data", [&] { return io::cell_fields(whole, zone); });
  in_phase("checking the mesh as pillowref check would", [&] {
    std::vector<check::Report>& claims = r.summary.claims;
    const UniformRefinementZone<D>* selection = refines_every_axis<D>(opt) ? &zone : nullptr;
    const check::Report rep = check::external_check_claim(
        check::check_refined_arrays<D>(whole.points, whole.elements, &mesh.grid(), selection, opt.refinement));
    for (check::Report& c : claims)
      if (c.claim == check::Claim::ExternalCheck) c = rep;
    r.ok = r.ok && rep.ok;
  });
  return whole;
}

template <int D>
int run_refine(const RefineRequest& q, std::ostream& out, std::ostream& err) {
  const MemoryLimit limit = memory_limit(q.max_memory);
  // Not a structured binding: the memory hook below captures the zone, and clang 14 (the fuzz build) takes no
  // binding into a lambda.
  std::pair<StructuredGrid<D>, UniformRefinementZone<D>> problem =
      in_phase("reading the grid and the selection", [&] { return build_problem<D>(q); });
  const auto grid = std::make_shared<const StructuredGrid<D>>(std::move(problem.first));
  const UniformRefinementZone<D>& zone = problem.second;
  const RefinementOptions opt = refinement_options<D>(q);
  const SmoothOptions sopt = smooth_options(q);
  // A refinement on a window that writes no mesh holds the window's cells only (refine_problem()): each window
  // it tries (the first holds every selection but those whose transition reaches unusually far), and the whole
  // grid when a claim fails on one, is held to the limit before it starts.
  const bool smoothing = sopt.method != SmoothMethod::None;
  const bool window_only = !q.whole_grid && q.output.empty() && q.levels.empty() && !q.metrics &&
                           smooths_on_window(sopt) && refines_on_window(Materialise::Window, *grid, zone);
  const std::string what =
      "refine of " + std::to_string(grid->cell_count()) + " cells (" + std::to_string(zone.size()) + " selected)";
  const BeforeWindow<D> within_limit = [&](const CellWindow<D>& w) {
    require_memory(what,
                   w.is_whole(grid->extents()) ? refinement_memory_estimate(*grid, zone, smoothing, q.refinement)
                                               : window_memory_estimate(*grid, zone, w, smoothing, q.refinement),
                   limit);
  };
  if (window_only)
    within_limit(windows_to_try(zone).front());
  else
    require_memory(what, refinement_memory_estimate(*grid, zone, smoothing, q.refinement), limit);
  output_encoding(q);  // a bad --zlib fails before the work
  // Open the outputs first: a path that cannot be written fails before the work.
  std::unique_ptr<io::OutputFile> mesh_file = q.output.empty() ? nullptr : io::open_mesh_output(q.output);
  std::unique_ptr<io::OutputFile> summary_file =
      q.summary.empty() ? nullptr : std::make_unique<io::OutputFile>(q.summary);
  if (!q.levels.empty()) {
    if (q.metrics) throw std::invalid_argument("--metrics takes one level (pillowref quality measures a nested mesh)");
    const std::vector<LevelSpec> specs = parse_level_specs(q.levels);
    int levels = 1;
    for (const LevelSpec& l : specs) levels = std::max(levels, l.level);
    const LevelRegion<D> region = [&specs](int l, const StructuredGrid<D>& g, const UniformRefinementZone<D>&) {
      UniformRefinementZone<D> z(g.extents());
      for (const LevelSpec& s : specs)
        if (s.level == l) try {
            apply_selection(s.spec, true, g, z);
          } catch (const std::invalid_argument& e) {
            // apply_selection names the spec as --select's; this one is --level's
            std::string m = e.what();
            const std::string sel = "--select ";
            throw std::invalid_argument(m.rfind(sel, 0) == 0 ? "--level " + std::to_string(l) + ":" + m.substr(sel.size())
                                                             : m);
          }
      return z;
    };
    require_memory("refine over " + std::to_string(levels) + " nested levels",
                   std::max(nested_memory_floor<D>(grid->extents(), levels),
                            refinement_memory_estimate(*grid, zone, sopt.method != SmoothMethod::None, 2)),
                   limit);
    const NestedRefined<D> r = refine_nested<D>(grid, zone, levels, region, opt, sopt);
    return commit_refinement<D>(q, io::MeshArrays<D>{r.mesh.points, r.mesh.elements}, r.fields, r.summary,
                                r.failed_external_check(), r.ok, std::move(mesh_file), std::move(summary_file), out,
                                err);
  }
  Refined<D> r =
      refine_problem<D>(grid, zone, opt, sopt, q.metrics, q.whole_grid ? Materialise::WholeGrid : Materialise::Window,
                        window_only ? within_limit : BeforeWindow<D>{});
  const Mesh<D>& mesh = r.checked.result.mesh;
  if (!mesh.window().is_whole(grid->extents()) && mesh_file) {
    const WholeMesh<D> whole = put_back(r, zone, opt);
    return commit_refinement<D>(q, io::MeshArrays<D>{whole.points, whole.elements}, r.fields, r.summary,
                                r.failed_external_check(), r.ok, std::move(mesh_file), std::move(summary_file), out,
                                err);
  }
  return commit_refinement<D>(q, io::MeshArrays<D>{mesh.points(), mesh.elements()}, r.fields, r.summary,
                              r.failed_external_check(), r.ok, std::move(mesh_file), std::move(summary_file), out, err);
}

template <int D>
int commit_refinement(const RefineRequest& q, const io::MeshArrays<D>& mesh, const io::CellFields& fields,
                      const Summary& summary, const check::Report* failed_external_check, bool ok,
                      std::unique_ptr<io::OutputFile> mesh_file, std::unique_ptr<io::OutputFile> summary_file,
                      std::ostream& out, std::ostream& err) {
  std::vector<io::OutputFile*> outputs;
  if (const check::Report* bad = failed_external_check; bad && mesh_file) {
    err << "pillowref refine: " << q.output << " not written: the refined mesh fails pillowref check ("
        << bad->violations << " violations; first " << bad->first << ")\n";
    mesh_file.reset();  // discarded: no file, no temporary
  }
  if (mesh_file) {
    in_phase("writing " + q.output, [&] { io::write_mesh<D>(*mesh_file, mesh, fields, output_encoding(q)); });
    outputs.push_back(mesh_file.get());
  }
  if (summary_file) {
    in_phase("writing " + q.summary, [&] { summary_file->stream() << summary_json(summary); });
    outputs.push_back(summary_file.get());
  }
  io::commit_together(outputs);
  if (!q.quiet) out << to_table(summary);
  return ok ? 0 : 3;
}

}  // namespace pillow::app
