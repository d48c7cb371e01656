/// @file table_4_1.cpp
/// `pillowref compare` (table_4_1.hpp).

#include "table_4_1.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>

#include "../common/app/front_ends.hpp"
#include "table_3_1.hpp"
#include "table_3_1_shapes.hpp"
#include "table_4_1_shapes.hpp"

namespace pillow {

const std::vector<Table41Reference>& table_4_1_reference() {
  static const std::vector<Table41Reference> ref = [] {
    std::vector<Table41Reference> r;
    // Table 3-1 gives Cubit's 3-refinement quality on its shapes, and the thesis's Alternative D.
    for (const Table31Reference& t : table_3_1_reference())
      r.push_back({t.shape, std::nullopt, std::nullopt, t.thesis_min_sj_before[3], t.thesis_min_sj_after[3],
                   t.three_refinement_before, t.three_refinement_after});
    // Table 4-1.
    r.push_back({"test-a", 6432, 17236, 0.2182, 0.4999, -0.07213, 0.2981});
    r.push_back({"test-b", 26472, 72444, 0.0000, 0.3810, -0.07230, 0.2659});
    return r;
  }();
  return ref;
}

std::vector<ComparisonRow> compute_comparison(const SmoothOptions& smoothing) {
  std::vector<Shape<3>> shapes = table_3_1_shapes();
  for (Shape<3>& s : table_4_1_shapes()) shapes.push_back(std::move(s));
  std::vector<ComparisonRow> rows;
  for (const Shape<3>& shape : shapes) {
    const auto grid = std::make_shared<const StructuredGrid<3>>(shape.grid);
    const UniformRefinementZone<3> zone = shape.zone();
    auto run = [&](int refinement) {
      RefinementOptions opt;
      opt.alternative = Alternative::D;
      opt.refinement = refinement;
      const auto start = std::chrono::steady_clock::now();
      const app::Refined<3> r = app::refine_problem<3>(grid, zone, opt, smoothing, false);
      RefinementFigures f;
      f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      f.increase = static_cast<long>(r.summary.elements - r.summary.original_cells);
      f.before = r.summary.min_scaled_jacobian;
      f.after = r.summary.smoothing ? r.summary.smoothing->min_scaled_jacobian_after : f.before;
      f.claims = r.ok;
      return f;
    };
    ComparisonRow row{shape.name, zone.size(), run(2), run(3)};
    rows.push_back(row);
  }
  return rows;
}

std::string format_comparison(const std::vector<ComparisonRow>& rows, bool smoothed) {
  std::ostringstream o;
  auto fixed = [](double v, int digits) {
    std::ostringstream t;
    t << std::fixed << std::setprecision(digits) << v;
    return t.str();
  };
  o << "Thesis Table 4-1 recomputed: two-refinement by pillowing (Alternative D) against three-refinement\n"
       "(the same kernel, one-layer pairs), every claim checked; increase = final hexes minus the grid's cells;\n"
       "SJ = minimum scaled Jacobian (thesis Fig. 1-1) before and after "
    << (smoothed ? "smoothing (refine's default, optimize)" : "smoothing (none asked: after = before)")
    << "; time = wall seconds of refine.\n\n";
  o << std::left << std::setw(14) << "shape" << std::right << std::setw(9) << "selected" << std::setw(10) << "2-ref +"
    << std::setw(10) << "3-ref +" << std::setw(8) << "ratio" << std::setw(11) << "2 before" << std::setw(10)
    << "2 after" << std::setw(11) << "3 before" << std::setw(10) << "3 after" << std::setw(9) << "2 time"
    << std::setw(9) << "3 time" << std::setw(8) << "claims" << "\n";
  for (const ComparisonRow& r : rows)
    o << std::left << std::setw(14) << r.shape << std::right << std::setw(9) << r.selected << std::setw(10)
      << r.two.increase << std::setw(10) << r.three.increase << std::setw(8) << fixed(r.ratio(), 2) << std::setw(11)
      << fixed(r.two.before, 4) << std::setw(10) << fixed(r.two.after, 4) << std::setw(11) << fixed(r.three.before, 4)
      << std::setw(10) << fixed(r.three.after, 4) << std::setw(9) << fixed(r.two.seconds, 1) << std::setw(9)
      << fixed(r.three.seconds, 1) << std::setw(8) << (r.two.claims && r.three.claims ? "hold" : "FAIL") << "\n";
  o << "\nThe thesis's figures (its two-refinement coded in Cubit; Cubit's own three-refinement; Table 4-1 for the\n"
       "test models, Table 3-1 for its shapes, where no increase of the whole mesh is given):\n\n";
  auto opt = [&](const auto& v, int digits) -> std::string {
    if (!v) return "-";
    if constexpr (std::is_same_v<std::decay_t<decltype(*v)>, long>) return std::to_string(*v);
    else return fixed(*v, digits);
  };
  o << std::left << std::setw(14) << "shape" << std::right << std::setw(10) << "2-ref +" << std::setw(10) << "3-ref +"
    << std::setw(8) << "ratio" << std::setw(11) << "2 before" << std::setw(10) << "2 after" << std::setw(11)
    << "3 before" << std::setw(10) << "3 after" << "\n";
  for (const ComparisonRow& r : rows)
    for (const Table41Reference& t : table_4_1_reference())
      if (t.shape == r.shape) {
        const std::string ratio = t.two_increase && t.three_increase
                                      ? fixed(static_cast<double>(*t.three_increase) / *t.two_increase, 2)
                                      : std::string("-");
        o << std::left << std::setw(14) << t.shape << std::right << std::setw(10) << opt(t.two_increase, 0)
          << std::setw(10) << opt(t.three_increase, 0) << std::setw(8) << ratio << std::setw(11)
          << opt(t.two_before, 4) << std::setw(10) << opt(t.two_after, 4) << std::setw(11) << opt(t.three_before, 4)
          << std::setw(10) << opt(t.three_after, 4) << "\n";
      }
  // The thesis's remarks (Ch. 4), checked on our rows.
  bool fewer = true, thesis_before = true, thesis_after = true;
  // The rows where two-refinement's minimum is below three-refinement's, as "shape (two < three)".
  std::string worse_before, worse_after;
  auto note_worse = [&](std::string& list, const ComparisonRow& r, double two, double three) {
    if (two >= three) return;
    list += (list.empty() ? "" : ", ") + r.shape + " (" + fixed(two, 4) + " < " + fixed(three, 4) + ")";
  };
  for (const ComparisonRow& r : rows) {
    fewer = fewer && r.ratio() > 2;
    note_worse(worse_before, r, r.two.before, r.three.before);
    note_worse(worse_after, r, r.two.after, r.three.after);
    for (const Table41Reference& t : table_4_1_reference())
      if (t.shape == r.shape) {
        thesis_before = thesis_before && (!t.two_before || r.two.before >= *t.two_before);
        thesis_after = thesis_after && (!t.two_after || !smoothed || r.two.after >= *t.two_after);
      }
  }
  auto verdict = [](bool b) { return b ? "yes" : "NO"; };
  auto rows_verdict = [](const std::string& worse) { return worse.empty() ? std::string("yes") : "NO on " + worse; };
  o << "\nThesis Ch. 4, on our rows:\n"
    << "  two-refinement yields fewer elements by more than a factor of 2 (ratio > 2):    " << verdict(fewer) << "\n"
    << "  two-refinement quality at least three-refinement's, before smoothing:        " << rows_verdict(worse_before)
    << "\n"
    << "  two-refinement quality at least three-refinement's, after smoothing:         "
    << (smoothed ? rows_verdict(worse_after) : "not smoothed") << "\n"
    << "  our two-refinement at least the thesis's before smoothing:                   " << verdict(thesis_before)
    << "\n"
    << "  our two-refinement at least the thesis's after smoothing:                    "
    << (smoothed ? verdict(thesis_after) : "not smoothed") << "\n";
  return o.str();
}

}  // namespace pillow

namespace pillow::app {

int run_compare(const SmoothOptions& smoothing, std::ostream& out) {
  const auto rows = compute_comparison(smoothing);
  out << format_comparison(rows, smoothing.method != SmoothMethod::None);
  for (const auto& r : rows)
    if (!r.two.claims || !r.three.claims) return 3;
  return 0;
}

}  // namespace pillow::app
