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
  s.original_cells = m.grid().cell_count();
  s.urz_cells = urz.size();
  s.elements = m.element_count();
  int target = 1;
  for (std::size_t p = 0; p < r.passes.size(); ++p) target *= r.refinement;
  std::int64_t non_urz_elements = 0;
  for (std::int64_t c = 0; c < s.original_cells; ++c) {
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
  for (ElementId e = 0; e < m.element_count(); ++e) {
    const CornerPoints<D> x = corner_points(m, e);
    const double q = scaled_jacobian<D>(x);
    mn = std::min(mn, q);
    sum += q;
    s.nonpositive_corners += nonpositive_corners<D>(x);
    const int bin = std::clamp(static_cast<int>(std::floor((q + 1) * 10)), 0, 19);
    ++s.scaled_jacobian_histogram[bin];
  }
  s.min_scaled_jacobian = mn;
  s.mean_scaled_jacobian = m.element_count() ? sum / m.element_count() : 0;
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
