/// @file summary.cpp
/// The summary as JSON and as a table (summary.hpp).

#include <nlohmann/json.hpp>

#include "summary.hpp"

namespace pillow {

nlohmann::ordered_json to_json(const Summary& s) {
  nlohmann::ordered_json j;
  j["dimension"] = s.dimension;
  j["alternative"] = std::string(1, s.alternative);
  j["refinement"] = s.refinement;
  j["original_cells"] = s.original_cells;
  j["urz_cells"] = s.urz_cells;
  j["elements"] = s.elements;
  j["urz_elements"] = s.urz_elements;
  j["urz_cells_not_refined"] = s.urz_cells_not_refined;
  j["tz_cells"] = s.tz_cells;
  j["tz_increase"] = s.tz_increase;
  j["whole_grid_elements"] = s.whole_grid_elements;
  j["more_elements_than_whole_grid"] = s.elements > s.whole_grid_elements;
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
    j["smoothing"] = {{"method", std::string(to_string(m.method))},
                      {"scope", m.scope == SmoothScope::All ? "all" : "created"},
                      {"sweeps", m.sweeps},
                      {"movable_nodes", m.movable_nodes},
                      {"moved_nodes", m.moved_nodes},
                      {"untangle_left", m.untangle_left},
                      {"min_scaled_jacobian_before", m.min_scaled_jacobian_before},
                      {"min_scaled_jacobian_after", m.min_scaled_jacobian_after}};
  }
  if (s.quality) j["metrics"] = to_json(*s.quality);
  if (!s.levels.empty()) {
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    for (const LevelSummary& l : s.levels) {
      nlohmann::ordered_json h = nlohmann::ordered_json::object();
      for (const auto& [k, v] : l.tz_histogram) h[std::to_string(k)] = v;
      levels.push_back({{"level", l.level},
                        {"grid_cells", l.grid_cells},
                        {"region_cells", l.region_cells},
                        {"elements_added", l.elements_added},
                        {"elements", l.elements},
                        {"tz_cells", l.tz_cells},
                        {"tz_histogram", h},
                        {"min_scaled_jacobian", l.min_scaled_jacobian}});
    }
    j["levels"] = levels;
  }
  if (s.kept_elements) j["kept_elements"] = *s.kept_elements;
  if (!s.claims.empty()) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    for (const auto& r : s.claims) {
      nlohmann::ordered_json k{
          {"claim", std::string(check::claim_name(r.claim))}, {"holds", r.ok}, {"violations", r.violations}};
      if (r.level) k["level"] = r.level;
      if (!r.ok) k["first_violation"] = r.first;
      c.push_back(k);
    }
    j["claims"] = c;
  }
  return j;
}

std::string to_table(const Summary& s) {
  std::ostringstream o;
  auto row = [&](const std::string& k, const std::string& v) {
    o << "  " << std::left << std::setw(static_cast<int>(std::max<std::size_t>(24, k.size() + 2))) << k << v << "\n";
  };
  row("dimension", std::to_string(s.dimension));
  row("alternative", std::string(1, s.alternative));
  row("refinement", std::to_string(s.refinement));
  row("original_cells", std::to_string(s.original_cells));
  row("urz_cells", std::to_string(s.urz_cells));
  row("elements", std::to_string(s.elements));
  row("urz_elements", std::to_string(s.urz_elements));
  row("tz_cells", std::to_string(s.tz_cells));
  row("tz_increase", std::to_string(s.tz_increase));
  if (s.elements > s.whole_grid_elements)
    row("warning", "this selection gives more elements (" + std::to_string(s.elements) +
                       ") than refining the whole grid would (" + std::to_string(s.whole_grid_elements) +
                       "): refine every cell instead");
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
  row("min_scaled_jacobian", q.str() + (!s.levels.empty() ? ", the final mesh" : s.smoothing ? ", before smoothing" : ""));
  row("nonpositive_corners", std::to_string(s.nonpositive_corners));
  std::string hist;
  for (int b = 0; b < 20; ++b)
    if (s.scaled_jacobian_histogram[b]) {
      std::ostringstream t;
      t << std::fixed << std::setprecision(1) << "[" << -1.0 + 0.1 * b << "," << -0.9 + 0.1 * b
        << "): " << s.scaled_jacobian_histogram[b];
      hist += (hist.empty() ? "" : ", ") + t.str();
    }
  row("scaled_jacobian_hist", hist);
  row("conformal", s.conformal ? "true" : "false (" + s.conformal_first_violation + ")");
  if (s.smoothing) {
    std::ostringstream t;
    t << to_string(s.smoothing->method) << " (" << (s.smoothing->scope == SmoothScope::All ? "all" : "created")
      << " nodes, " << s.smoothing->sweeps << " sweeps, " << s.smoothing->moved_nodes << " of "
      << s.smoothing->movable_nodes << " movable nodes moved): min scaled Jacobian " << std::fixed
      << std::setprecision(4) << s.smoothing->min_scaled_jacobian_before << " -> "
      << s.smoothing->min_scaled_jacobian_after;
    row("smoothing", t.str());
  }
  for (const LevelSummary& l : s.levels) {
    std::ostringstream t;
    std::string h;
    for (const auto& [k, v] : l.tz_histogram) h += (h.empty() ? "" : ", ") + std::to_string(k) + ": " + std::to_string(v);
    t << l.region_cells << " of " << l.grid_cells << " cells, " << l.elements_added << " elements added, "
      << l.elements << " in the mesh, tz {" << h << "}, min scaled Jacobian " << std::fixed << std::setprecision(4)
      << l.min_scaled_jacobian;
    row("level " + std::to_string(l.level), t.str());
  }
  if (s.kept_elements) row("kept_elements", std::to_string(*s.kept_elements) + " (centroid inside the geometry)");
  for (const auto& r : s.claims)
    row(std::string(check::claim_name(r.claim)) + (r.level ? " (level " + std::to_string(r.level) + ")" : ""),
        r.ok ? "holds" : "FAILS, " + std::to_string(r.violations) + " violation(s); first: " + r.first);
  if (s.quality) o << "metrics (final mesh; definitions: common/quality/metrics.hpp)\n" << to_table(*s.quality);
  return o.str();
}

std::string summary_json(const Summary& s) { return to_json(s).dump(2) + "\n"; }

}  // namespace pillow
