#pragma once
/// @file claims.hpp
/// Every claim of the register (proofs/README.md, SPEC §4) checked on one
/// refinement: C1 all-quad/hex, C2 conformal, C3 pairing rule (on every
/// shrink set, before its pillow), C4 element counts, C5 positive
/// Jacobians, C6 geometry preserved. C7 (determinism) compares two runs:
/// same_mesh(). The tests, the exhaustive proofs and `pillowref refine` all
/// use these functions.

#include <cstring>
#include <string>
#include <vector>

#include "../two_refinement.hpp"
#include "conformity.hpp"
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

/// Claims C1, C2, C4, C5, C6 of a finished refinement; C3 comes from the
/// sweep (refine_and_check) and is passed in.
template <int D>
std::vector<Report> check_result(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Report pairing) {
  std::vector<Report> out;
  out.push_back(all_cubes(r.mesh));
  out.push_back(conformal(r.mesh));
  pairing.claim = "C3-pairing-rule";
  out.push_back(std::move(pairing));
  out.push_back(element_counts(r, urz));
  out.push_back(positive_jacobians(r.mesh));
  out.push_back(geometry_preserved(r.mesh, urz));
  return out;
}

/// Two-refine and check every claim.
/// @param observer  called as well, after the pairing-rule check.
template <int D>
CheckedRefinement<D> refine_and_check(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                      const RefinementObserver<D>& observer = {}) {
  Report pairing;
  RefinementObserver<D> obs = observer;
  obs.selected = [&](const Mesh<D>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
    const PairingContext ctx{pass, rule, opt.pair_offset, uses_congruence(opt.alternative), opt.saddle_repair};
    pairing_rule(mesh, urz, s, ctx, pairing);
    if (observer.selected) observer.selected(mesh, s, pass, rule);
  };
  CheckedRefinement<D> out{two_refine(grid, urz, opt, obs), {}};
  out.reports = check_result(out.result, urz, std::move(pairing));
  return out;
}

/// Claim C7: two meshes are identical, bit for bit (same elements in the
/// same order, same node coordinates, same element records).
template <int D>
Report same_mesh(const Mesh<D>& a, const Mesh<D>& b) {
  Report r;
  r.claim = "C7-deterministic";
  if (a.element_count() != b.element_count() || a.node_count() != b.node_count()) {
    r.fail("the runs made " + std::to_string(a.element_count()) + " and " + std::to_string(b.element_count()) + " elements, " + std::to_string(a.node_count()) + " and " +
           std::to_string(b.node_count()) + " nodes");
    return r;
  }
  for (ElementId e = 0; e < a.element_count(); ++e)
    if (a.element(e) != b.element(e) || a.info(e).cell != b.info(e).cell || a.info(e).created_pass != b.info(e).created_pass) {
      r.fail("element " + std::to_string(e) + " differs between the runs");
      break;
    }
  for (NodeId n = 0; n < a.node_count(); ++n)
    if (std::memcmp(a.param(n).data(), b.param(n).data(), sizeof(double) * D) != 0) {
      r.fail("node " + std::to_string(n) + " is placed differently by the runs");
      break;
    }
  return r;
}

}  // namespace pillow::check
