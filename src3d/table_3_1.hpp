#pragma once
/// @file table_3_1.hpp
/// Thesis Table 3-1 recomputed: the increase in transition-zone hexes and the
/// minimum scaled Jacobian of Alternatives A–D on the five test regions,
/// beside the thesis's numbers and SPEC §2's ("these rules").

#include <array>
#include <string>
#include <vector>

namespace pillow {

/// The published and specified figures for one shape (index 0..3 = A..D).
struct Table31Reference {
  std::string shape;
  int selected = 0;
  std::array<int, 4> thesis_increase{};
  std::array<int, 4> spec_increase{};
  std::array<double, 4> thesis_min_sj_before{};
  std::array<double, 4> thesis_min_sj_after{};
  double three_refinement_before = 0, three_refinement_after = 0;
};

/// Thesis Table 3-1 and SPEC §2, as published (typed in from those two
/// documents; tests/test_table_3_1.cpp compares the engine against it).
const std::vector<Table31Reference>& table_3_1_reference();

/// One computed row.
struct Table31Row {
  std::string shape;
  char alternative = 'D';
  bool saddle_repair = true;
  int selected = 0;
  long urz_elements = 0;
  long tz_increase = 0;
  int manifold_repairs = 0, saddle_repairs = 0;
  double min_scaled_jacobian = 0;      ///< before smoothing (placement alone)
  double after_laplace = 0;            ///< after `--smooth laplace` (its default scope)
  double after_optimize = 0;           ///< after `--smooth optimize` (the default smoother)
  bool smoothing_kept_domain = false;  ///< claim S1 and C5 after both smoothers
  long nonpositive_corners = 0;
  bool conformal = false;
};

/// Run A–D (saddle repair on; and A with it off, as SPEC §2 notes) on the five shapes.
std::vector<Table31Row> compute_table_3_1();

/// The rows beside the reference, as text: the counts, then the minimum
/// scaled Jacobians before and after smoothing beside the thesis's and
/// Cubit's 3-refinement, with issue 4's targets checked.
std::string format_table_3_1(const std::vector<Table31Row>& rows);

/// Issue 4's targets for one row: before smoothing above the thesis's value
/// (B and D); after the default smoothing above the thesis's value and
/// Cubit's 3-refinement value (D), and at least 0.5 on the cube and stair.
/// @return "" when the row has no target, else "met" or what it missed.
std::string table_3_1_target(const Table31Row& row);

}  // namespace pillow
