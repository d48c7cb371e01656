#pragma once
/// @file summary.hpp
/// The refinement summary (issue 2): counts in the terms of thesis Table 3-1
/// and §2.2 "Note on number of hexes refined", quality, and conformality.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../check/conformity.hpp"
#include "../quality/element_quality.hpp"
#include "../quality/quality_report.hpp"
#include "../smooth/smooth.hpp"
#include "../kernel/two_refinement.hpp"

namespace pillow {

struct Summary {
  int dimension = 0;
  char alternative = 'D';
  std::int64_t original_cells = 0;
  std::int64_t urz_cells = 0;
  std::int64_t elements = 0;
  std::int64_t urz_elements = 0;        ///< elements descending from Ω_URZ cells ("replacing", Table 3-1)
  std::int64_t urz_cells_not_refined = 0;  ///< Ω_URZ cells not holding exactly 2^passes elements
  std::int64_t tz_cells = 0;            ///< non-Ω_URZ cells ever in a shrink set
  std::int64_t tz_increase = 0;         ///< elements from non-Ω_URZ cells minus those cells (Table 3-1 "increase")
  std::map<int, std::int64_t> tz_histogram;  ///< elements per transition-zone cell -> cells
  std::vector<int> new_elements_per_pass;
  int manifold_repairs = 0;
  int saddle_repairs = 0;
  int residual_saddles = 0;
  double min_scaled_jacobian = 0;
  double mean_scaled_jacobian = 0;
  std::vector<std::int64_t> scaled_jacobian_histogram;  ///< 20 bins of width 0.1 over [-1, 1]
  std::int64_t nonpositive_corners = 0;
  bool conformal = false;
  std::string conformal_first_violation;
  std::vector<check::Report> claims;  ///< every claim of the register, when checked (check/claims.hpp)
  std::optional<SmoothReport> smoothing;  ///< when a smoother ran (the other figures are before it)
  std::optional<QualityReport> quality;   ///< --metrics: every metric, on the final mesh
};

/// Summarise a refinement.
template <int D>
Summary summarize(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Alternative alt) {
  Summary s;
  const Mesh<D>& m = r.mesh;
  s.dimension = D;
  s.alternative = to_char(alt);
  s.original_cells = m.grid().cell_count();
  s.urz_cells = urz.size();
  s.elements = m.element_count();
  const int target = 1 << static_cast<int>(r.passes.size());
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
  const check::Report conf = check::conformal(m);
  const check::Report cubes = check::all_cubes(m);
  s.conformal = conf.ok && cubes.ok;
  s.conformal_first_violation = conf.ok ? cubes.first : conf.first;
  return s;
}

inline nlohmann::ordered_json to_json(const Summary& s) {
  nlohmann::ordered_json j;
  j["dimension"] = s.dimension;
  j["alternative"] = std::string(1, s.alternative);
  j["original_cells"] = s.original_cells;
  j["urz_cells"] = s.urz_cells;
  j["elements"] = s.elements;
  j["urz_elements"] = s.urz_elements;
  j["urz_cells_not_refined"] = s.urz_cells_not_refined;
  j["tz_cells"] = s.tz_cells;
  j["tz_increase"] = s.tz_increase;
  nlohmann::ordered_json h = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.tz_histogram) h[std::to_string(k)] = v;
  j["tz_histogram"] = h;
  j["new_elements_per_pass"] = s.new_elements_per_pass;
  j["manifold_repairs"] = s.manifold_repairs;
  j["saddle_repairs"] = s.saddle_repairs;
  j["residual_saddles"] = s.residual_saddles;
  j["min_scaled_jacobian"] = s.min_scaled_jacobian;
  j["mean_scaled_jacobian"] = s.mean_scaled_jacobian;
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (int b = 0; b < 20; ++b) {
    bins.push_back({{"from", -1.0 + 0.1 * b}, {"to", -0.9 + 0.1 * b}, {"elements", s.scaled_jacobian_histogram[b]}});
  }
  j["scaled_jacobian_histogram"] = bins;
  j["nonpositive_corners"] = s.nonpositive_corners;
  j["conformal"] = s.conformal;
  if (!s.conformal) j["conformal_first_violation"] = s.conformal_first_violation;
  if (s.smoothing) {
    const SmoothReport& m = *s.smoothing;
    j["smoothing"] = {{"method", std::string(to_string(m.method))}, {"scope", m.scope == SmoothScope::All ? "all" : "created"}, {"sweeps", m.sweeps},
                      {"movable_nodes", m.movable_nodes}, {"moved_nodes", m.moved_nodes}, {"untangle_left", m.untangle_left},
                      {"min_scaled_jacobian_before", m.min_scaled_jacobian_before}, {"min_scaled_jacobian_after", m.min_scaled_jacobian_after}};
  }
  if (s.quality) j["metrics"] = to_json(*s.quality);
  if (!s.claims.empty()) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    for (const auto& r : s.claims) {
      nlohmann::ordered_json k{{"claim", r.claim}, {"holds", r.ok}, {"violations", r.violations}};
      if (!r.ok) k["first_violation"] = r.first;
      c.push_back(k);
    }
    j["claims"] = c;
  }
  return j;
}

/// The summary as an aligned two-column table.
inline std::string to_table(const Summary& s) {
  std::ostringstream o;
  auto row = [&](const std::string& k, const std::string& v) {
    o << "  " << std::left << std::setw(static_cast<int>(std::max<std::size_t>(24, k.size() + 2))) << k << v << "\n";
  };
  row("dimension", std::to_string(s.dimension));
  row("alternative", std::string(1, s.alternative));
  row("original_cells", std::to_string(s.original_cells));
  row("urz_cells", std::to_string(s.urz_cells));
  row("elements", std::to_string(s.elements));
  row("urz_elements", std::to_string(s.urz_elements));
  row("tz_cells", std::to_string(s.tz_cells));
  row("tz_increase", std::to_string(s.tz_increase));
  std::string h;
  for (const auto& [k, v] : s.tz_histogram) h += (h.empty() ? "" : ", ") + std::to_string(k) + ": " + std::to_string(v);
  row("tz_histogram", "{" + h + "}  (elements per cell: cells)");
  std::string p;
  for (int n : s.new_elements_per_pass) p += (p.empty() ? "" : ", ") + std::to_string(n);
  row("new_elements_per_pass", "[" + p + "]");
  row("manifold_repairs", std::to_string(s.manifold_repairs));
  row("saddle_repairs", std::to_string(s.saddle_repairs));
  row("residual_saddles", std::to_string(s.residual_saddles));
  std::ostringstream q;
  q << std::fixed << std::setprecision(4) << s.min_scaled_jacobian << " (mean " << s.mean_scaled_jacobian << ")";
  row("min_scaled_jacobian", q.str() + (s.smoothing ? ", before smoothing" : ""));
  row("nonpositive_corners", std::to_string(s.nonpositive_corners));
  std::string hist;
  for (int b = 0; b < 20; ++b)
    if (s.scaled_jacobian_histogram[b]) {
      std::ostringstream t;
      t << std::fixed << std::setprecision(1) << "[" << -1.0 + 0.1 * b << "," << -0.9 + 0.1 * b << "): " << s.scaled_jacobian_histogram[b];
      hist += (hist.empty() ? "" : ", ") + t.str();
    }
  row("scaled_jacobian_hist", hist);
  row("conformal", s.conformal ? "true" : "false (" + s.conformal_first_violation + ")");
  if (s.smoothing) {
    std::ostringstream t;
    t << to_string(s.smoothing->method) << " (" << (s.smoothing->scope == SmoothScope::All ? "all" : "created") << " nodes, " << s.smoothing->sweeps
      << " sweeps, " << s.smoothing->moved_nodes << " of " << s.smoothing->movable_nodes << " movable nodes moved): min scaled Jacobian " << std::fixed
      << std::setprecision(4) << s.smoothing->min_scaled_jacobian_before << " -> " << s.smoothing->min_scaled_jacobian_after;
    row("smoothing", t.str());
  }
  for (const auto& r : s.claims)
    row(r.claim, r.ok ? "holds" : "FAILS, " + std::to_string(r.violations) + " violation(s); first: " + r.first);
  if (s.quality) o << "metrics (final mesh; definitions: common/quality/metrics.hpp)\n" << to_table(*s.quality);
  return o.str();
}

}  // namespace pillow
