#pragma once
/// @file adapt_command.inl
/// Bodies of adapt_command.hpp.

#include <stdexcept>

#include "adapt_command.hpp"
#include "nested_refine.hpp"

namespace pillow::app {

template <int D>
UniformRefinementZone<D> surface_cells(const StructuredGrid<D>& grid, const geometry::Solid& solid,
                                       const UniformRefinementZone<D>* candidates) {
  UniformRefinementZone<D> z(grid.extents());
  auto test = [&](std::int64_t c) {
    if (geometry::cut_by_surface<D>(solid, grid_cell_corners(grid, c))) z.set(c, true);
  };
  if (candidates)
    for (std::int64_t c : candidates->cells()) test(c);
  else
    for (std::int64_t c = 0; c < grid.cell_count(); ++c) test(c);
  return z;
}

template <int D>
UniformRefinementZone<D> dilated(const UniformRefinementZone<D>& zone, int radius) {
  if (radius == 0) return zone;
  UniformRefinementZone<D> out(zone.extents());
  for (std::int64_t c : zone.cells()) {
    const Index<D> i = zone.index(c);
    Index<D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = std::max(0, i[d] - radius);
      hi[d] = std::min(zone.extents()[d], i[d] + radius + 1);
    }
    out.set_box(lo, hi, true);
  }
  return out;
}

template <int D>
int run_adapt(const AdaptRequest& q, std::ostream& out, std::ostream& err) {
  const RefineRequest& b = q.base;
  if (q.geometry.empty())
    throw std::invalid_argument("adapt: give --geometry (e.g. sphere:8,8,8,5, or a .stl or .obj file)");
  if (q.levels < 1 || q.levels > 6) throw std::invalid_argument("--levels " + std::to_string(q.levels) + ": 1 to 6");
  const MemoryLimit limit = memory_limit(b.max_memory);
  geometry::Solid solid;
  for (const std::string& g : q.geometry) solid.add(geometry::parse_part(g, D));
  auto [built_grid, unused] = in_phase("reading the grid", [&] { return build_problem<D>(b, false); });
  const auto grid = std::make_shared<const StructuredGrid<D>>(std::move(built_grid));
  const RefinementOptions opt = refinement_options<D>(b);
  const SmoothOptions sopt = smooth_options(b);
  const int margin = nesting_margin<D>(opt.alternative);
  const std::vector<int> widen = adapt_widening(q.levels, margin);
  const UniformRefinementZone<D> zone1 =
      in_phase("finding the cells the surface cuts", [&] { return dilated<D>(surface_cells<D>(*grid, solid, nullptr), widen[0]); });
  if (zone1.empty()) throw std::invalid_argument("adapt: the surface of the geometry passes through no cell of the grid");
  require_memory("adapt of " + std::to_string(grid->cell_count()) + " cells over " + std::to_string(q.levels) +
                     " levels (" + std::to_string(zone1.size()) + " at level 1)",
                 std::max(nested_memory_floor<D>(grid->extents(), q.levels),
                          refinement_memory_estimate(*grid, zone1, sopt.method != SmoothMethod::None, 2)),
                 limit);
  output_encoding(b);  // a bad --zlib fails before the work
  std::unique_ptr<io::OutputFile> mesh_file = b.output.empty() ? nullptr : io::open_mesh_output(b.output);
  std::unique_ptr<io::OutputFile> summary_file =
      b.summary.empty() ? nullptr : std::make_unique<io::OutputFile>(b.summary);

  // Level l: the cut cells among level l-1's children, widened, and only those that nest.
  const LevelRegion<D> region = [&](int l, const StructuredGrid<D>& g, const UniformRefinementZone<D>& coarser) {
    const UniformRefinementZone<D> candidates = children(coarser);
    const UniformRefinementZone<D> wide = dilated<D>(surface_cells<D>(g, solid, &candidates), widen[l - 1]);
    UniformRefinementZone<D> z(wide.extents());
    for (std::int64_t c : wide.cells())
      if (nests<D>(coarser, wide.index(c), margin)) z.set(c, true);
    return z;
  };
  NestedRefined<D> r = refine_nested<D>(grid, zone1, q.levels, region, opt, sopt);

  if (!q.keep_inside)
    return commit_refinement<D>(b, io::MeshArrays<D>{r.mesh.points, r.mesh.elements}, r.fields, r.summary,
                                r.failed_external_check(), r.ok, std::move(mesh_file), std::move(summary_file), out,
                                err);
  // --keep inside: the elements whose centroid is inside, their nodes renumbered.
  std::vector<std::array<NodeId, Cube<D>::corners>> kept;
  std::vector<Point<D>> points;
  std::vector<NodeId> renumber(r.mesh.points.size(), -1);
  io::CellFields fields = r.fields;
  for (io::CellField& f : fields) f.values.clear();
  for (std::size_t e = 0; e < r.mesh.elements.size(); ++e) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (NodeId n : r.mesh.elements[e]) centre.template head<D>() += r.mesh.points[n] / Cube<D>::corners;
    if (!solid.inside(centre)) continue;
    std::array<NodeId, Cube<D>::corners> v = r.mesh.elements[e];
    for (NodeId& n : v) {
      NodeId& m = renumber[static_cast<std::size_t>(n)];
      if (m == -1) {
        m = static_cast<NodeId>(points.size());
        points.push_back(r.mesh.points[n]);
      }
      n = m;
    }
    kept.push_back(v);
    for (std::size_t k = 0; k < fields.size(); ++k) fields[k].values.push_back(r.fields[k].values[e]);
  }
  if (kept.empty()) throw std::invalid_argument("adapt --keep inside: no element's centroid is inside the geometry");
  r.summary.kept_elements = static_cast<std::int64_t>(kept.size());
  r.summary.claims.push_back(in_phase("checking the kept elements", [&] {
    return check::external_check_claim(check::check_refined_arrays<D>(points, kept, nullptr, nullptr, 2));
  }));
  r.ok = r.ok && r.summary.claims.back().ok;
  return commit_refinement<D>(b, io::MeshArrays<D>{points, kept}, fields, r.summary, r.failed_external_check(), r.ok,
                              std::move(mesh_file), std::move(summary_file), out, err);
}

}  // namespace pillow::app
