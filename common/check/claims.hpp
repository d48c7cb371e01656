#pragma once
/// @file claims.hpp
/// Every claim of the register (proofs/README.md, SPEC §4) checked on one
/// refinement: C1 all-quad/hex, C2 conformal, C3 pairing rule (on every
/// shrink set, before its pillow), C4 element counts, C5 positive
/// Jacobians, C6 geometry preserved. C7 (determinism) compares two runs:
/// same_mesh(). The tests, the exhaustive proofs and `pillowref refine` all
/// use these functions.

#include <memory>
#include <string>
#include <vector>

#include "../kernel/refinement_window.hpp"
#include "../kernel/two_refinement.hpp"
#include "conformity.hpp"
#include "determinism.hpp"
#include "element_counts.hpp"
#include "external/check_refinement.hpp"
#include "geometry.hpp"
#include "jacobian.hpp"
#include "pairing_rule.hpp"
#include "report.hpp"

namespace pillow::check {

/// A refinement and the report of every claim on it, in register order.
template <int D>
struct CheckedRefinement {
  RefinementResult<D> result;
  std::vector<Report> reports;  ///< C1 .. C6, then the external check when it ran
  bool ok() const {
    for (const Report& r : reports)
      if (!r.ok) return false;
    return true;
  }
  /// The first failing claim, or nullptr.
  const Report* first_failure() const {
    for (const Report& r : reports)
      if (!r.ok) return &r;
    return nullptr;
  }
};

/// Claims C1, C2, C4, C5, C6 of a finished refinement.
/// @param pairing  C3, gathered on every shrink set during the sweep.
/// @param pillows  each pillow's element-count change against its |F|,
///                 gathered during the sweep (part of C4).
/// @return the six reports in register order.
template <int D>
std::vector<Report> check_result(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Report pairing,
                                 const Report& pillows);

/// Two-refine and check every claim (thesis §2.2–2.3 through two_refine()).
/// @param grid      shared with the result (two_refine()).
/// @param observer  called as well, after this function's own callbacks.
/// @param external  also run `pillowref check` on the result (check_refinement());
///                  a caller that moves the nodes afterwards (smoothing) runs it
///                  on what it writes instead.
/// @param how       Materialise::Window: refine on a window where it gives the
///                  whole grid's refinement (refines_on_window(),
///                  two_refine_on_window()): the claims and the external check
///                  are then the window's (check_refinement()), and a
///                  claim that fails there is checked again on the whole grid's
///                  refinement, whose reports name the whole grid's elements.
///                  The observer sees every sweep the windows make, and
///                  `before_window` every window before its refinement starts (the
///                  whole grid's too, before a check again there).
/// @post reports holds C1–C6 in register order, then the external check when
///       `external`; C7 needs two runs (same_mesh()).
template <int D>
CheckedRefinement<D> refine_and_check(std::shared_ptr<const StructuredGrid<D>> grid,
                                      const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                      const RefinementObserver<D>& observer = {}, bool external = true,
                                      Materialise how = Materialise::WholeGrid,
                                      const BeforeWindow<D>& before_window = {});

/// The same on a copy of `grid`, which the result then owns.
template <int D>
CheckedRefinement<D> refine_and_check(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                                      const RefinementOptions& opt, const RefinementObserver<D>& observer = {},
                                      bool external = true) {
  return refine_and_check<D>(std::make_shared<const StructuredGrid<D>>(grid), urz, opt, observer, external);
}

extern template CheckedRefinement<2> refine_and_check<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                         const UniformRefinementZone<2>&, const RefinementOptions&,
                                                         const RefinementObserver<2>&, bool, Materialise,
                                                         const BeforeWindow<2>&);
extern template CheckedRefinement<3> refine_and_check<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                         const UniformRefinementZone<3>&, const RefinementOptions&,
                                                         const RefinementObserver<3>&, bool, Materialise,
                                                         const BeforeWindow<3>&);
extern template std::vector<Report> check_result<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz,
                                                    Report pairing, const Report& pillows);
extern template std::vector<Report> check_result<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz,
                                                    Report pairing, const Report& pillows);

}  // namespace pillow::check
