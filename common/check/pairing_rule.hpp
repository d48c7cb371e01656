#pragma once
/// @file pairing_rule.hpp
/// Claim C3, the pairing rule (thesis §1.3.1, §2.2.1, §2.3.1–2.3.3, §3.1;
/// SPEC §1, §4): every shrink set lies in one aligned slice pair of its
/// pass, holds R and every element of the pair sharing a node with R, its
/// closure is congruent (Alternatives B, C and D), and it is pillowed along a
/// surface F that is a manifold and (with saddle repair) saddle-free, up to
/// the saddles the repair reports it could not remove within the pair.
///
/// Called on each shrink set before its pillow (RefinementObserver::selected).
/// Independent of the selection code: F is rebuilt from S's membership by
/// matching facet node sets and applying SPEC §3's boundary rule directly;
/// the manifold condition is re-tested from ridge counts and node links; the
/// congruence closure is recomputed from R and compared. Only the saddle
/// test reuses the kernel's definition (surface_defects: the SPEC label rule
/// plus the geometric cone rule of INTERPRETATIONS I3), checked on the
/// independently rebuilt F.

#include <algorithm>
#include <array>
#include <numeric>
#include <string>
#include <vector>

#include "../kernel/alternative.hpp"
#include "../kernel/mesh.hpp"
#include "../kernel/pillow_surface.hpp"
#include "../kernel/shrink_set.hpp"
#include "../kernel/slice_pair.hpp"
#include "../kernel/uniform_refinement_zone.hpp"
#include "parametric.hpp"
#include "report.hpp"

namespace pillow::check {

/// What the pairing rule of one shrink set is checked against.
struct PairingContext {
  int pass = 0;  ///< 0-based
  RefinementRule rule = RefinementRule::B;
  int pair_offset = 0;
  bool congruence = true;     ///< Alternatives B, C, D
  bool saddle_free = true;    ///< saddle repair on
  bool element_level = true;  ///< ShrinkSetSelection::Element (the closure is then recomputed exactly)
  int pair_width = 2;         ///< 2, or 1 for three-refinement
};

/// Add the pairing-rule violations of shrink set s to `r` (it stops at the
/// first one found for this shrink set).
/// @param mesh  the mesh S was selected in, before its pillow.
/// @param urz   Ω_URZ (R is derived from it and, for rule C, from shrink history).
/// @param s     the shrink set with its closure, repair nodes, F and residual saddles.
/// @param ctx   pass, rule, pair offset and options the selection ran with.
template <int D>
void pairing_rule(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const ShrinkSet& s,
                  const PairingContext& ctx, Report& r);

extern template void pairing_rule<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, const ShrinkSet& s,
                                     const PairingContext& ctx, Report& r);
extern template void pairing_rule<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz, const ShrinkSet& s,
                                     const PairingContext& ctx, Report& r);

}  // namespace pillow::check
