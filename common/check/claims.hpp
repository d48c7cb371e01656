#pragma once
/// @file claims.hpp
/// Every claim of the register (proofs/README.md, SPEC §4) checked on one
/// refinement: C1 all-quad/hex, C2 conformal, C3 pairing rule (on every
/// shrink set, before its pillow), C4 element counts, C5 positive
/// Jacobians, C6 geometry preserved. C7 (determinism) compares two runs:
/// same_mesh(). The tests, the exhaustive proofs and `pillowref refine` all
/// use these functions.

#include <string>
#include <vector>

#include "../kernel/two_refinement.hpp"
#include "conformity.hpp"
#include "determinism.hpp"
#include "element_counts.hpp"
#include "geometry.hpp"
#include "jacobian.hpp"
#include "pairing_rule.hpp"
#include "report.hpp"

namespace pillow::check {

/// A refinement and the report of every claim on it, in register order.
template <int D>
struct CheckedRefinement {
  RefinementResult<D> result;
  std::vector<Report> reports;  ///< C1 .. C6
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
std::vector<Report> check_result(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Report pairing, const Report& pillows) {
  std::vector<Report> out;
  out.push_back(all_cubes(r.mesh));
  out.push_back(conformal(r.mesh));
  pairing.claim = "C3-pairing-rule";
  out.push_back(std::move(pairing));
  Report counts = element_counts(r, urz);
  if (!pillows.ok) counts.fail(pillows.first);
  out.push_back(std::move(counts));
  out.push_back(positive_jacobians(r.mesh));
  out.push_back(geometry_preserved(r.mesh, urz));
  return out;
}

/// Two-refine and check every claim (thesis §2.2–2.3 through two_refine()).
/// @param observer  called as well, after this function's own callbacks.
/// @post reports holds C1–C6 in register order; C7 needs two runs (same_mesh()).
template <int D>
CheckedRefinement<D> refine_and_check(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                      const RefinementObserver<D>& observer = {}) {
  Report pairing, pillows;
  std::int64_t before = 0;
  RefinementObserver<D> obs;
  obs.selected = [&](const Mesh<D>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
    const PairingContext ctx{pass, rule, opt.pair_offset, uses_congruence(opt.alternative), opt.saddle_repair,
                             opt.selection == ShrinkSetSelection::Element};
    pairing_rule(mesh, urz, s, ctx, pairing);
    before = mesh.element_count();
    if (observer.selected) observer.selected(mesh, s, pass, rule);
  };
  obs.pillowed = [&](const Mesh<D>& mesh, const ShrinkSet& s, const PairRecord& rec) {
    if (mesh.element_count() - before != static_cast<std::int64_t>(s.surface.size()))
      pillows.fail("the pillow of pass X" + std::to_string(rec.pass + 1) + ", layer " + std::to_string(rec.pair.first_layer) + " added " +
                   std::to_string(mesh.element_count() - before) + " elements for |F| = " + std::to_string(s.surface.size()));
    if (observer.pillowed) observer.pillowed(mesh, s, rec);
  };
  CheckedRefinement<D> out{two_refine(grid, urz, opt, obs), {}};
  out.reports = check_result(out.result, urz, std::move(pairing), pillows);
  return out;
}

}  // namespace pillow::check
