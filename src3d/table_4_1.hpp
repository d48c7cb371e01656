#pragma once
/// @file table_4_1.hpp
/// `pillowref compare`: thesis Table 4-1 recomputed. Two-refinement by
/// pillowing (Alternative D) against three-refinement (the same kernel with
/// one-layer pairs, INTERPRETATIONS I24) on the five Table 3-1 shapes and
/// the two Ch. 4 test models: the increase in the number of hexes, the
/// minimum scaled Jacobian before and after smoothing, the element ratio,
/// and the wall time of each refinement (every claim checked, as `refine`
/// does), beside the thesis's figures (its own two-refinement in Cubit and
/// Cubit's three-refinement).

#include <optional>
#include <string>
#include <vector>

#include "../common/smooth/smooth_options.hpp"

namespace pillow {

/// The thesis's figures for one region: Table 4-1 for test-a and test-b;
/// Table 3-1's 3-refinement quality for its shapes (no increase given there).
struct Table41Reference {
  std::string shape;
  std::optional<long> two_increase, three_increase;
  std::optional<double> two_before, two_after, three_before, three_after;
};
const std::vector<Table41Reference>& table_4_1_reference();

/// One refinement of one region.
struct RefinementFigures {
  long increase = 0;  ///< final elements minus the grid's cells
  double before = 0, after = 0;  ///< minimum scaled Jacobian before and after smoothing (after = before without)
  double seconds = 0;            ///< wall time of refining, checking and smoothing
  bool claims = false;           ///< every claim holds (the external check included)
};

struct ComparisonRow {
  std::string shape;
  long selected = 0;
  RefinementFigures two, three;
  double ratio() const { return two.increase ? static_cast<double>(three.increase) / two.increase : 0; }
};

/// @param smoothing  the smoother after each refinement (`refine`'s default: optimize, every node)
std::vector<ComparisonRow> compute_comparison(const SmoothOptions& smoothing);

/// The rows as two tables (ours; the thesis's), with the remarks of thesis Ch. 4 checked.
std::string format_comparison(const std::vector<ComparisonRow>& rows, bool smoothed);

}  // namespace pillow
