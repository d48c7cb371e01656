#pragma once
/// @file summary.hpp
/// The refinement summary (issue 2): counts in the terms of thesis Table 3-1
/// and §2.2 "Note on number of hexes refined", quality, and conformality.

#include <nlohmann/json_fwd.hpp>

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../check/conformity.hpp"
#include "../kernel/two_refinement.hpp"
#include "../quality/element_quality.hpp"
#include "../quality/quality_report.hpp"
#include "../smooth/smooth.hpp"

namespace pillow {

/// One level of a nested refinement (kernel/nested_levels.hpp), as the summary reports it.
struct LevelSummary {
  int level = 1;
  std::int64_t grid_cells = 0;      ///< cells of the level's grid (2^(l-1) N per axis)
  std::int64_t region_cells = 0;    ///< cells of its region (its Ω_URZ)
  std::int64_t elements_added = 0;  ///< elements its pillows added
  std::int64_t elements = 0;        ///< elements of the final mesh with this level
  std::int64_t tz_cells = 0;        ///< cells of its transition zone (outside its region, in a shrink set)
  std::map<int, std::int64_t> tz_histogram;  ///< elements per transition-zone cell -> cells, in the level's own result
  double min_scaled_jacobian = 0;   ///< over the final mesh's elements of this level
};

struct Summary {
  int dimension = 0;
  char alternative = 'D';
  int refinement = 2;  ///< 2 (two-refinement) or 3 (three-refinement)
  std::int64_t original_cells = 0;
  std::int64_t urz_cells = 0;
  std::int64_t elements = 0;
  std::int64_t urz_elements = 0;           ///< elements descending from Ω_URZ cells ("replacing", Table 3-1)
  std::int64_t urz_cells_not_refined = 0;  ///< Ω_URZ cells not holding exactly 2^passes elements
  std::int64_t tz_cells = 0;               ///< non-Ω_URZ cells ever in a shrink set
  std::int64_t tz_increase = 0;            ///< elements from non-Ω_URZ cells minus those cells (Table 3-1 "increase")
  /// Elements of refining every cell of the grid (2^passes each). A selection
  /// so scattered that `elements` exceeds it is better refined whole: the
  /// summary warns (issue 14).
  std::int64_t whole_grid_elements = 0;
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
  std::vector<check::Report> claims;      ///< every claim of the register, when checked (check/claims.hpp)
  std::optional<SmoothReport> smoothing;  ///< when a smoother ran (the other figures are before it)
  std::optional<QualityReport> quality;   ///< --metrics: every metric, on the final mesh
  /// Nested levels (`--level`, `adapt`): one entry per level, level 1 first; empty for one level.
  /// With levels, `elements` and the scaled-Jacobian figures are the final mesh's, the other keys level 1's.
  std::vector<LevelSummary> levels;
  /// `adapt --keep inside`: the elements written (those whose centroid is inside the geometry).
  std::optional<std::int64_t> kept_elements;
};

/// Summarise a refinement.
/// @param checked  the claims already checked on r (check::check_result, refine_and_check), or null: the summary's
///                 `conformal` keys then come from their C1 and C2 instead of a second check of the whole mesh.
template <int D>
Summary summarize(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Alternative alt,
                  const std::vector<check::Report>* checked = nullptr);

nlohmann::ordered_json to_json(const Summary& s);
/// The summary as JSON text, 2-space indent, ending in a newline (`--summary`).
std::string summary_json(const Summary& s);

/// The summary as an aligned two-column table.
std::string to_table(const Summary& s);

extern template Summary summarize<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz,
                                     Alternative alt, const std::vector<check::Report>* checked);
extern template Summary summarize<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz,
                                     Alternative alt, const std::vector<check::Report>* checked);

}  // namespace pillow
