#pragma once
/// @file pairing_rule.hpp
/// Claim C3, the pairing rule (thesis §1.3.1, §2.2.1, §2.3.1–2.3.3, §3.1;
/// SPEC §1, §4): every shrink set lies in one aligned slice pair of its
/// pass, holds R and every element of the pair sharing a node with R, is
/// closed by congruence for Alternatives B, C and D, and is pillowed along
/// a surface F that is a manifold and (with saddle repair) saddle-free, up
/// to the saddles the repair reports it could not remove within the pair.
///
/// Called on each shrink set before its pillow (RefinementObserver::selected).
/// F is recomputed here from S's membership, independently of the F the
/// selection returned, and compared with it.

#include <algorithm>
#include <string>
#include <vector>

#include "../alternative.hpp"
#include "../element_marks.hpp"
#include "../mesh.hpp"
#include "../pillow_surface.hpp"
#include "../shrink_set.hpp"
#include "../slice_pair.hpp"
#include "../uniform_refinement_zone.hpp"
#include "report.hpp"

namespace pillow::check {

/// What the pairing rule of one shrink set is checked against.
struct PairingContext {
  int pass = 0;                ///< 0-based
  RefinementRule rule = RefinementRule::B;
  int pair_offset = 0;
  bool congruence = true;      ///< Alternatives B, C, D
  bool saddle_free = true;     ///< saddle repair on
};

/// Add the pairing-rule violations of shrink set s (selected in `mesh`,
/// before its pillow) to `r`.
template <int D>
void pairing_rule(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const ShrinkSet& s, const PairingContext& ctx, Report& r) {
  r.claim = "C3-pairing-rule";
  const SlicePair& p = s.pair;
  const int d = p.axis;
  const int extent = mesh.grid().extent(d);
  const std::string where = "pass X" + std::to_string(ctx.pass + 1) + ", pair of layers " + std::to_string(p.first_layer) +
                            (p.layers == 2 ? "-" + std::to_string(p.first_layer + 1) : "") + " on axis " + std::to_string(d + 1) + ": ";
  if (!(p == slice_pair_of_layer(d, extent, ctx.pair_offset, p.first_layer))) {
    r.fail(where + "is not an aligned slice pair");
    return;
  }
  if (!std::is_sorted(s.elements.begin(), s.elements.end()) || std::adjacent_find(s.elements.begin(), s.elements.end()) != s.elements.end()) {
    r.fail(where + "the shrink set's elements are not distinct and sorted");
    return;
  }
  auto in_s = [&](ElementId e) { return std::binary_search(s.elements.begin(), s.elements.end(), e); };
  auto in_pair = [&](ElementId e) { return p.contains_layer(mesh.layer(e, d)); };
  auto name = [&](ElementId e) { return "element " + std::to_string(e) + " (in " + cell_name(mesh.grid(), mesh.info(e).cell) + ")"; };

  for (ElementId e : s.elements)
    if (!in_pair(e)) return r.fail(where + name(e) + " is in the shrink set but outside the pair");

  // R and its node neighbourhood within the pair.
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    if (!in_pair(e)) continue;
    const ElementInfo& i = mesh.info(e);
    const bool in_r = urz.contains(i.cell) || (ctx.rule == RefinementRule::C && i.shrink_pass >= 0 && i.shrink_pass < ctx.pass);
    if (!in_r) continue;
    if (!in_s(e)) return r.fail(where + name(e) + " is in R but not in the shrink set");
    for (NodeId n : mesh.element(e))
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o) && !in_s(o)) return r.fail(where + name(o) + " shares node " + std::to_string(n) + " with R but is not in the shrink set");
  }

  // Congruence holds for the closure, before any repair: SPEC §2's counts
  // need the repair not to re-close it (INTERPRETATIONS I2).
  auto in_closure = [&](ElementId e) { return std::binary_search(s.closure.begin(), s.closure.end(), e); };
  if (!std::includes(s.elements.begin(), s.elements.end(), s.closure.begin(), s.closure.end()))
    return r.fail(where + "the congruence closure is not contained in the shrink set");
  if (ctx.congruence)
    for (ElementId e : s.closure)
      for (int side = 0; side < 2; ++side) {
        const auto nb = mesh.across(e, Cube<D>::facet(d, side));
        if (nb && in_pair(nb->element) && (mesh.info(nb->element).sheet_mask >> d & 1) && !in_closure(nb->element))
          return r.fail(where + "not congruent: " + name(nb->element) + " lies across the axis-" + std::to_string(d + 1) + " face of " + name(e) + " but is not in the shrink set");
      }

  Marks marks;
  for (ElementId e : s.elements) marks.insert(e);
  const std::vector<Facet> f = pillow_surface(mesh, s.elements, marks, p);
  if (f != s.surface) return r.fail(where + "the pillow surface F (" + std::to_string(s.surface.size()) + " faces) is not the boundary of the shrink set (" + std::to_string(f.size()) + " faces)");
  const SurfaceDefects defects = surface_defects(mesh, f, ctx.saddle_free);
  if (!defects.manifold.empty()) return r.fail(where + "F is not a manifold at node " + std::to_string(defects.manifold.front()));
  if (!ctx.saddle_free) return;
  // A saddle may remain only where the repair was exhausted: every element of
  // the pair within two rings of the node is in S, and it was reported.
  if (static_cast<int>(defects.saddle.size()) > s.residual_saddles)
    return r.fail(where + "F has a saddle at node " + std::to_string(defects.saddle.front()) + " that the repair neither removed nor reported");
  for (NodeId n : defects.saddle)
    for (ElementId o : mesh.elements_of_node(n))
      if (in_pair(o))
        for (NodeId m : mesh.element(o))
          for (ElementId q : mesh.elements_of_node(m))
            if (in_pair(q) && !in_s(q))
              return r.fail(where + "F has a saddle at node " + std::to_string(n) + " although " + name(q) + ", two rings away, could still have been added");
}

}  // namespace pillow::check
