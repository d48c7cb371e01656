#pragma once
/// @file nested_refine.inl
/// Bodies of nested_refine.hpp.

#include <stdexcept>
#include <string>

#include "../check/input_grid.hpp"
#include "../check/nested_counts.hpp"
#include "../check/smoothing.hpp"
#include "../kernel/memory_estimate.hpp"
#include "../smooth/smooth.hpp"
#include "memory_budget.hpp"
#include "nested_refine.hpp"

namespace pillow::app {

template <int D>
const check::Report* NestedRefined<D>::failed_external_check() const {
  for (const check::Report& r : summary.claims)
    if (r.claim == check::Claim::ExternalCheck && !r.ok) return &r;
  return nullptr;
}

namespace nested_detail {

template <int D>
std::string index_name(const Index<D>& c) {
  std::string s = "(";
  for (int d = 0; d < D; ++d) s += (d ? "," : "") + std::to_string(c[d]);
  return s + ")";
}

/// Level l's region on its grid, checked: not empty, nested in level l-1's.
template <int D>
UniformRefinementZone<D> nested_region(int l, const StructuredGrid<D>& grid, const UniformRefinementZone<D>& coarser,
                                       const LevelRegion<D>& region, Alternative alt) {
  UniformRefinementZone<D> z = region(l, grid, coarser);
  if (z.empty()) throw std::invalid_argument("level " + std::to_string(l) + "'s region is empty");
  const int margin = nesting_margin<D>(alt);
  if (const auto bad = nesting_violation<D>(coarser, z, margin))
    throw std::invalid_argument("level " + std::to_string(l) + "'s region: cell " + index_name<D>(*bad) +
                                " is closer than " + std::to_string(margin) + " level-" + std::to_string(l) +
                                " cells to a cell outside level " + std::to_string(l - 1) +
                                "'s region (the nesting condition, README \"Nested levels\")");
  return z;
}

/// Nodes shared by an element of an Ω_URZ cell and an element outside Ω_URZ.
template <int D>
std::vector<char> zone_boundary_nodes(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  std::vector<char> outside(static_cast<std::size_t>(mesh.node_count()), 0), out(outside.size(), 0);
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    if (!urz.contains(mesh.info(e).cell))
      for (NodeId n : mesh.element(e)) outside[static_cast<std::size_t>(n)] = 1;
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    if (urz.contains(mesh.info(e).cell))
      for (NodeId n : mesh.element(e)) out[static_cast<std::size_t>(n)] = outside[static_cast<std::size_t>(n)];
  return out;
}

/// Cells whose elements the passes changed: more than one element, or in a shrink set.
template <int D>
std::vector<char> touched_cells(const RefinementResult<D>& r) {
  std::vector<char> t(r.ever_in_shrink_set.size(), 0);
  for (std::size_t c = 0; c < t.size(); ++c)
    t[c] = touched_cell<D>(r.mesh, r.ever_in_shrink_set, static_cast<std::int64_t>(c));
  return t;
}

}  // namespace nested_detail

template <int D>
std::uint64_t nested_memory_floor(const Index<D>& extents, int levels) {
  constexpr std::uint64_t kLevelGridBytesPerNode = 64;  // positions twice, coarse node, ring (level_grid())
  std::uint64_t bytes = kBaseBytes;
  for (int l = 1; l <= levels; ++l) {
    std::int64_t cells = 1, nodes = 1;
    for (int d = 0; d < D; ++d) {
      const std::int64_t n = static_cast<std::int64_t>(extents[d]) << (l - 1);
      cells *= n;
      nodes *= n + 1;
      if (nodes > kMaxNodes)
        throw std::invalid_argument("level " + std::to_string(l) + "'s grid would have more than " +
                                    std::to_string(kMaxNodes) + " nodes (" + std::to_string(extents[d] << (l - 1)) +
                                    " cells on axis " + std::to_string(d + 1) + "): fewer levels or a smaller grid");
    }
    bytes += (kBytesPerGridCell + (l > 1 ? kLevelGridBytesPerNode : 0)) * static_cast<std::uint64_t>(cells);
  }
  return bytes;
}

template <int D>
NestedRefined<D> refine_nested(std::shared_ptr<const StructuredGrid<D>> grid, const UniformRefinementZone<D>& zone1,
                               int levels, const LevelRegion<D>& region, const RefinementOptions& opt,
                               const SmoothOptions& sopt, bool external) {
  if (opt.refinement != 2)
    throw std::invalid_argument("nested levels are two-refinement: three-refinement takes one level");
  if (levels < 1) throw std::invalid_argument("at least one level");
  if (levels > 1 && !refines_every_axis<D>(opt))
    throw std::invalid_argument("nested levels refine along every axis: --axes with fewer than " + std::to_string(D) +
                                " axes takes one level");
  NestedRefined<D> out;
  std::vector<Summary> before;  // each level's own summary, before its smoothing
  std::shared_ptr<const StructuredGrid<D>> g = grid;
  out.zones.push_back(zone1);
  for (int l = 1; l <= levels; ++l) {
    const std::string lv = "level " + std::to_string(l);
    if (l >= 2) {
      LevelGrid<D> lg = in_phase(lv + ": its grid", [&] {
        return level_grid<D>(out.levels.back().result.mesh, out.zones.back());
      });
      if (const check::Report r = check::positively_oriented(*lg.grid); !r.ok)
        throw std::runtime_error(lv + "'s grid (level " + std::to_string(l - 1) +
                                 "'s uniform elements and the cells around them) is not positively oriented: " +
                                 r.first);
      out.zones.push_back(nested_detail::nested_region<D>(l, *lg.grid, out.zones.back(), region, opt.alternative));
      out.coarse_nodes.push_back(std::move(lg.coarse_node));
      g = lg.grid;
    }
    check::CheckedRefinement<D> c =
        in_phase(lv + ": refining", [&] { return check::refine_and_check<D>(g, out.zones.back(), opt, {}, false); });
    before.push_back(summarize(c.result, out.zones.back(), opt.alternative, &c.reports));
    if (sopt.method != SmoothMethod::None) {
      SmoothOptions so = sopt;
      if (l >= 2) so.scope = SmoothScope::Created;  // the nodes it shares with level l-1 stay
      // Below the last level, the nodes on the Ω_URZ's boundary stay too: the next level's grid
      // takes them, and its placeholder cells outside the zone (coarse-map nodes) must stay positive.
      if (l < levels) so.fixed_nodes = nested_detail::zone_boundary_nodes(c.result.mesh, out.zones.back());
      in_phase(lv + ": smoothing", [&] {
        Mesh<D>& mesh = c.result.mesh;
        const std::vector<Point<D>> at = mesh.points();
        const SmoothReport rep = smooth(mesh, so);
        if (l == 1) before.back().smoothing = rep;
        for (check::Report r : {check::smoothing_preserved(at, mesh), check::positive_jacobians(mesh)}) {
          if (r.claim == check::Claim::PositiveJacobians) r.claim = check::Claim::PositiveJacobiansAfterSmoothing;
          c.reports.push_back(r);
        }
      });
    }
    for (check::Report& r : c.reports) r.level = l;
    out.touched.push_back(nested_detail::touched_cells(c.result));
    out.levels.push_back(std::move(c));
  }

  std::vector<LevelInput<D>> inputs;
  for (int l = 0; l < levels; ++l)
    inputs.push_back({&out.levels[l].result.mesh, &out.zones[l], &out.levels[l].result.ever_in_shrink_set,
                      l ? &out.coarse_nodes[l - 1] : nullptr});
  try {
    out.mesh = in_phase("composing the levels", [&] { return compose_levels<D>(inputs); });
  } catch (const std::logic_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (a region the nesting condition accepted; please report it)");
  }

  Summary& s = out.summary;
  s = before.front();
  s.claims.clear();
  for (const auto& c : out.levels) s.claims.insert(s.claims.end(), c.reports.begin(), c.reports.end());
  std::vector<const UniformRefinementZone<D>*> zp;
  std::vector<const std::vector<char>*> tp;
  for (int l = 0; l < levels; ++l) {
    zp.push_back(&out.zones[l]);
    tp.push_back(&out.touched[l]);
  }
  s.claims.push_back(check::nested_element_counts<D>(out.mesh, zp, tp));
  if (external)
    s.claims.push_back(in_phase("checking the mesh as pillowref check would", [&] {
      return check::external_check_claim(
          check::check_refined_arrays<D>(out.mesh.points, out.mesh.elements, g.get(), &out.zones.back(), 2));
    }));

  // The final mesh's figures, overall and per level.
  const std::size_t ne = out.mesh.elements.size();
  s.elements = static_cast<std::int64_t>(ne);
  s.whole_grid_elements = s.original_cells;
  for (int l = 0; l < levels; ++l) s.whole_grid_elements *= Cube<D>::corners;
  s.scaled_jacobian_histogram.assign(20, 0);
  s.nonpositive_corners = 0;
  std::vector<double> level_min(levels + 1, 2.0);
  std::vector<std::int64_t> level_elements(levels + 1, 0);
  double sum = 0, mn = 2;
  io::CellFields f{{"original_cell", true, {}},
                   {"in_urz", true, {}},
                   {"level", true, {}},
                   {"created_pass", true, {}},
                   {"scaled_jacobian", false, {}}};
  for (std::size_t e = 0; e < ne; ++e) {
    CornerPoints<D> x;
    for (int c = 0; c < Cube<D>::corners; ++c) x[c] = out.mesh.points[out.mesh.elements[e][c]];
    const double q = scaled_jacobian<D>(x);
    mn = std::min(mn, q);
    sum += q;
    s.nonpositive_corners += nonpositive_corners<D>(x);
    ++s.scaled_jacobian_histogram[std::clamp(static_cast<int>(std::floor((q + 1) * 10)), 0, 19)];
    const int lv = out.mesh.level[e];
    level_min[lv] = std::min(level_min[lv], q);
    ++level_elements[lv];
    f[0].values.push_back(static_cast<double>(out.mesh.original_cell[e]));
    f[1].values.push_back(zone1.contains(out.mesh.original_cell[e]) ? 1 : 0);
    f[2].values.push_back(lv);
    f[3].values.push_back(out.mesh.created_pass[e]);
    f[4].values.push_back(q);
  }
  s.min_scaled_jacobian = mn;
  s.mean_scaled_jacobian = ne ? sum / static_cast<double>(ne) : 0;
  for (int l = 1; l <= levels; ++l) {
    const Summary& b = before[l - 1];
    LevelSummary ls;
    ls.level = l;
    ls.grid_cells = b.original_cells;
    ls.region_cells = b.urz_cells;
    ls.elements_added = b.elements - b.original_cells;
    ls.elements = level_elements[l];
    ls.tz_cells = b.tz_cells;
    ls.tz_histogram = b.tz_histogram;
    ls.min_scaled_jacobian = level_elements[l] ? level_min[l] : 0;
    s.levels.push_back(ls);
    s.conformal = s.conformal && b.conformal;
  }
  out.fields = std::move(f);
  out.ok = true;
  for (const check::Report& r : s.claims) out.ok = out.ok && r.ok;
  return out;
}

}  // namespace pillow::app
