/// @file table_3_1.cpp
/// `pillowref table`: thesis Table 3-1 beside our counts (see table_3_1.hpp).

#include "table_3_1.hpp"

#include "../common/app/front_ends.hpp"

#include <iomanip>
#include <sstream>

#include "../common/app/summary.hpp"
#include "../common/check/jacobian.hpp"
#include "../common/check/smoothing.hpp"
#include "../common/kernel/two_refinement.hpp"
#include "../common/numerics/conflict_order.hpp"
#include "../common/smooth/smooth.hpp"
#include "table_3_1_shapes.hpp"

namespace pillow {

const std::vector<Table31Reference>& table_3_1_reference() {
  static const std::vector<Table31Reference> ref = {
      {"cube",
       8,
       {216, 216, 288, 264},
       {216, 216, 288, 264},
       {0.4243, 0.4243, 0.3959, 0.3959},
       {0.5141, 0.5141, 0.5249, 0.5536},
       0.3076,
       0.2839},
      {"stair",
       48,
       {694, 696, 988, 864},
       {694, 696, 988, 864},
       {0.1489, 0.3919, -0.2475, 0.3919},
       {0.4266, 0.3703, 0.4813, 0.5169},
       0.2365,
       0.4316},
      {"tripod",
       32,
       {622, 630, 972, 808},
       {624, 630, 960, 808},
       {0.1489, 0.3919, -0.2475, 0.3919},
       {0.4091, 0.3472, 0.4446, 0.3652},
       0.1399,
       0.2880},
      {"chopped-odd",
       189,
       {1575, 1575, 1991, 1835},
       {1575, 1575, 1973, 1817},
       {0.0000, 0.2484, 0.3957, 0.2838},
       {0.4242, 0.4556, 0.4394, 0.4121},
       0.1159,
       0.3382},
      {"chopped-even",
       448,
       {2644, 2644, 3348, 3096},
       {2650, 2650, 3340, 3072},
       {-0.0710, 0.1106, 0.3959, 0.2112},
       {0.3202, 0.3715, 0.2547, 0.3867},
       0.1159,
       0.3098},
  };
  return ref;
}

std::vector<Table31Row> compute_table_3_1() {
  std::vector<Table31Row> rows;
  for (const Shape<3>& shape : table_3_1_shapes()) {
    const StructuredGrid<3> grid(shape.grid);
    const UniformRefinementZone<3> zone = shape.zone();
    auto run = [&](Alternative alt, bool saddle_repair) {
      RefinementOptions opt;
      opt.alternative = alt;
      opt.saddle_repair = saddle_repair;
      const RefinementResult<3> r = two_refine(grid, zone, opt);
      const Summary s = summarize(r, zone, alt);
      Table31Row row{shape.name,
                     to_char(alt),
                     saddle_repair,
                     static_cast<int>(s.urz_cells),
                     s.urz_elements,
                     s.tz_increase,
                     s.manifold_repairs,
                     s.saddle_repairs,
                     s.min_scaled_jacobian,
                     0,
                     0,
                     true,
                     s.nonpositive_corners,
                     s.conformal};
      // Each smoother with its default scope (app/refine_command.hpp).
      for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Optimize}) {
        Mesh<3> mesh = r.mesh;
        SmoothOptions so;
        so.method = m;
        so.scope = m == SmoothMethod::Laplace ? SmoothScope::Created : SmoothScope::All;
        so.threads = resolve_threads(0);  // every core: the same minimum on any count (README "Threads")
        const std::vector<Point<3>> before = mesh.points();
        const SmoothReport rep = smooth(mesh, so);
        (m == SmoothMethod::Laplace ? row.after_laplace : row.after_optimize) = rep.min_scaled_jacobian_after;
        row.smoothing_kept_domain = row.smoothing_kept_domain && check::smoothing_preserved(before, mesh).ok &&
                                    check::positive_jacobians(mesh).ok;
      }
      rows.push_back(row);
    };
    for (Alternative alt : {Alternative::A, Alternative::B, Alternative::C, Alternative::D}) run(alt, true);
    run(Alternative::A, false);
  }
  return rows;
}

std::string format_table_3_1(const std::vector<Table31Row>& rows) {
  std::ostringstream o;
  o << "Thesis Table 3-1: increase in transition-zone hexes, and minimum scaled Jacobian before smoothing\n"
    << "(thesis = Malone's Cubit results; SPEC = SPEC.md section 2 \"these rules\"; ours = this engine)\n\n";
  o << std::left << std::setw(14) << "shape" << std::setw(24) << "alternative" << std::right << std::setw(9)
    << "selected" << std::setw(10) << "replacing" << std::setw(8) << "thesis" << std::setw(7) << "SPEC" << std::setw(7)
    << "ours" << std::setw(7) << "=SPEC" << std::setw(9) << "repairs" << std::setw(12) << "thesis SJ" << std::setw(10)
    << "ours SJ" << std::setw(11) << "conformal"
    << "\n";
  for (const Table31Row& r : rows) {
    const Table31Reference* ref = nullptr;
    for (const auto& x : table_3_1_reference())
      if (x.shape == r.shape) ref = &x;
    const int k = r.alternative - 'A';
    std::ostringstream alt, rep, tsj, osj;
    alt << r.alternative << (r.saddle_repair ? "" : ", saddle repair off");
    rep << r.manifold_repairs << "+" << r.saddle_repairs;
    tsj << std::fixed << std::setprecision(4) << ref->thesis_min_sj_before[k];
    osj << std::fixed << std::setprecision(4) << r.min_scaled_jacobian;
    o << std::left << std::setw(14) << r.shape << std::setw(24) << alt.str() << std::right << std::setw(9) << r.selected
      << std::setw(10) << r.urz_elements << std::setw(8) << ref->thesis_increase[k] << std::setw(7)
      << ref->spec_increase[k] << std::setw(7) << r.tz_increase << std::setw(7)
      << (ref->spec_increase[k] == r.tz_increase ? "yes" : "no") << std::setw(9) << rep.str() << std::setw(12)
      << tsj.str() << std::setw(10) << osj.str() << std::setw(11) << (r.conformal ? "true" : "false") << "\n";
  }
  o << "\nMinimum scaled Jacobian (thesis Fig. 1-1) before and after smoothing; thesis = Cubit, mean-ratio smoother;\n"
       "ours: before = placement alone, laplace = --smooth laplace (created nodes), optimize = --smooth optimize (the "
       "default, all nodes).\n\n";
  o << std::left << std::setw(14) << "shape" << std::setw(24) << "alternative" << std::right << std::setw(15)
    << "thesis before" << std::setw(14) << "thesis after" << std::setw(13) << "ours before" << std::setw(10)
    << "laplace" << std::setw(10) << "optimize" << std::setw(8) << "valid"
    << "  target (issue 4)\n";
  auto fixed4 = [](double v) {
    std::ostringstream t;
    t << std::fixed << std::setprecision(4) << v;
    return t.str();
  };
  for (const Table31Row& r : rows) {
    const Table31Reference* ref = nullptr;
    for (const auto& x : table_3_1_reference())
      if (x.shape == r.shape) ref = &x;
    const int k = r.alternative - 'A';
    const std::string alt = std::string(1, r.alternative) + (r.saddle_repair ? "" : ", saddle repair off");
    o << std::left << std::setw(14) << r.shape << std::setw(24) << alt << std::right << std::setw(15)
      << fixed4(ref->thesis_min_sj_before[k]) << std::setw(14) << fixed4(ref->thesis_min_sj_after[k]) << std::setw(13)
      << fixed4(r.min_scaled_jacobian) << std::setw(10) << fixed4(r.after_laplace) << std::setw(10)
      << fixed4(r.after_optimize) << std::setw(8) << (r.smoothing_kept_domain ? "yes" : "NO") << "  "
      << table_3_1_target(r) << "\n";
    if (r.alternative == 'A' && !r.saddle_repair)
      o << std::left << std::setw(14) << r.shape << std::setw(24) << "Cubit 3-refinement" << std::right << std::setw(15)
        << fixed4(ref->three_refinement_before) << std::setw(14) << fixed4(ref->three_refinement_after) << "\n";
  }
  o << "\nrepairs = manifold + saddle repairs. SPEC section 2: its numbers hold with the saddle repair on, except\n"
       "Alternative A on the tripod and the even chopped corner, which hold with it off (rows \"A, saddle repair "
       "off\").\n"
       "valid = claim S1 (boundary kept, measure unchanged, minimum not lowered) and C5 hold after both smoothers.\n";
  return o.str();
}

std::string table_3_1_target(const Table31Row& r) {
  if (!r.saddle_repair || (r.alternative != 'B' && r.alternative != 'D')) return "";
  const Table31Reference* ref = nullptr;
  for (const auto& x : table_3_1_reference())
    if (x.shape == r.shape) ref = &x;
  const int k = r.alternative - 'A';
  std::string missed;
  auto miss = [&](const std::string& what) { missed += (missed.empty() ? "MISSED: " : "; ") + what; };
  if (!(r.min_scaled_jacobian > ref->thesis_min_sj_before[k])) miss("before <= thesis before");
  if (r.alternative == 'D') {
    if (!(r.after_optimize > ref->thesis_min_sj_after[k])) miss("after <= thesis after");
    if (!(r.after_optimize > ref->three_refinement_after)) miss("after <= 3-refinement after");
    if ((r.shape == "cube" || r.shape == "stair") && !(r.after_optimize >= 0.5)) miss("after < 0.5");
  }
  return missed.empty() ? "met" : missed;
}

}  // namespace pillow

namespace pillow::app {

int run_table(std::ostream& out) {
  const auto rows = compute_table_3_1();
  out << format_table_3_1(rows);
  for (const auto& r : rows)
    if (!r.conformal) return 3;
  return 0;
}

}  // namespace pillow::app
