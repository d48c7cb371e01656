#pragma once
/// @file summary.inl
/// Body of summarize() (summary.hpp).

#include "summary.hpp"

namespace pillow {

template <int D>
Summary summarize(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Alternative alt,
                  const std::vector<check::Report>* checked) {
  Summary s;
  const Mesh<D>& m = r.mesh;
  s.dimension = D;
  s.alternative = to_char(alt);
  s.refinement = r.refinement;
  const StructuredGrid<D>& grid = m.grid();
  // A refinement on a window (kernel/refinement_window.hpp) leaves the cells beyond it implicit: each is the
  // grid's own cell, one element, outside Ω_URZ and never in a shrink set.
  const CellWindow<D>& w = m.window();
  const bool whole = w.is_whole(grid.extents());
  const std::int64_t beyond = grid.cell_count() - w.cell_count();
  s.original_cells = grid.cell_count();
  s.urz_cells = urz.size();
  s.elements = m.element_count() + beyond;
  int target = 1;
  for (std::size_t p = 0; p < r.passes.size(); ++p) target *= r.refinement;
  std::int64_t non_urz_elements = beyond;
  for (std::int64_t local = 0; local < w.cell_count(); ++local) {
    const std::int64_t c = m.info(static_cast<ElementId>(local)).cell;  // original element `local` is its cell's
    const auto n = static_cast<std::int64_t>(m.elements_of_cell(c).size());
    if (urz.contains(c)) {
      s.urz_elements += n;
      s.urz_cells_not_refined += n != target;
    } else {
      non_urz_elements += n;
      if (r.ever_in_shrink_set[static_cast<std::size_t>(c)]) {
        ++s.tz_cells;
        ++s.tz_histogram[static_cast<int>(n)];
      }
    }
  }
  s.tz_increase = non_urz_elements - (s.original_cells - s.urz_cells);
  s.whole_grid_elements = s.original_cells * target;
  for (const auto& p : r.passes) s.new_elements_per_pass.push_back(p.new_elements);
  for (const auto& rep : r.repairs) (rep.kind == Repair::Kind::Manifold ? s.manifold_repairs : s.saddle_repairs)++;
  for (const auto& p : r.pairs) s.residual_saddles += p.residual_saddles;
  s.scaled_jacobian_histogram.assign(20, 0);
  double sum = 0, mn = 2;
  auto add_quality = [&](double q, int nonpositive) {
    mn = std::min(mn, q);
    sum += q;
    s.nonpositive_corners += nonpositive;
    ++s.scaled_jacobian_histogram[std::clamp(static_cast<int>(std::floor((q + 1) * 10)), 0, 19)];
  };
  auto add = [&](const CornerPoints<D>& x) { add_quality(scaled_jacobian<D>(x), nonpositive_corners<D>(x)); };
  if (whole) {
    for (ElementId e = 0; e < m.element_count(); ++e) add(corner_points(m, e));
  } else {
    // In the whole grid's element order (refinement_window.hpp's whole_element()), so that the mean is the
    // same sum, term for term. Every cell of a uniform grid has the same corner differences, exactly (small
    // integers), so one cell beyond the window stands for all of them.
    if (!grid.uniform()) throw std::logic_error("a summary of a window of a grid that is not uniform");
    const CornerPoints<D> beyond_corners = grid_cell_corners(grid, grid.cell_id(w.first_cell_beyond(grid.extents())));
    const double q_beyond = scaled_jacobian<D>(beyond_corners);
    const int corners_beyond = nonpositive_corners<D>(beyond_corners);
    for_each_index(Index<D>{}, grid.extents(), [&](const Index<D>& k) {
      if (w.contains(k))
        add(corner_points(m, static_cast<ElementId>(w.local_cell(k))));
      else
        add_quality(q_beyond, corners_beyond);
    });
    for (auto e = static_cast<ElementId>(w.cell_count()); e < m.element_count(); ++e) add(corner_points(m, e));
  }
  s.min_scaled_jacobian = mn;
  s.mean_scaled_jacobian = s.elements ? sum / static_cast<double>(s.elements) : 0;
  auto claim = [&](check::Claim c, auto&& run) {
    if (checked)
      for (const check::Report& rep : *checked)
        if (rep.claim == c) return rep;
    return run();
  };
  const check::Report conf = claim(check::Claim::Conformal, [&] { return check::conformal(m); });
  const check::Report cubes = claim(check::Claim::AllCubes, [&] { return check::all_cubes(m); });
  s.conformal = conf.ok && cubes.ok;
  s.conformal_first_violation = conf.ok ? cubes.first : conf.first;
  return s;
}

}  // namespace pillow
