#pragma once
/// @file placement_rules.hpp
/// What node placement's patches (kernel/placement_patch.hpp, step 6) must keep, checked between the mesh before
/// the step and after it: no minimum lower (corners; with the hex centres; in parametric space, down to
/// kParametricFloor), no shorter shortest edge, the grid's nodes where they were, every other node in its
/// parametric cell and on the grid planes it lay on, at the grid's map of its parameters.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "common/kernel/placement_patch.hpp"
#include "support/mesh_measures.hpp"

namespace pillow_test {

/// The first rule the step broke from `before` to `after`, in words; empty when it kept them all.
/// @pre after has before's nodes and elements (only positions differ).
template <int D>
std::string placement_patch_violation(const pillow::Mesh<D>& before, const pillow::Mesh<D>& after) {
  std::ostringstream o;
  if (after.node_count() != before.node_count() || after.element_count() != before.element_count())
    return "the step changed the mesh's nodes or elements";
  if (min_sj(after) < min_sj(before)) o << "minimum scaled Jacobian " << min_sj(before) << " -> " << min_sj(after);
  else if (min_verdict_sj(after) < min_verdict_sj(before))
    o << "Verdict's minimum " << min_verdict_sj(before) << " -> " << min_verdict_sj(after);
  else if (shortest_edge(after) < shortest_edge(before))
    o << "shortest edge " << shortest_edge(before) << " -> " << shortest_edge(after);
  else if (min_parametric_sj(after) < std::min(min_parametric_sj(before), pillow::kParametricFloor))
    o << "parametric minimum " << min_parametric_sj(before) << " -> " << min_parametric_sj(after);
  if (!o.str().empty()) return o.str();
  const auto grid_nodes = static_cast<pillow::NodeId>(after.grid().node_count());
  for (pillow::NodeId n = 0; n < after.node_count(); ++n) {
    const pillow::Point<D>& u0 = before.param(n);
    const pillow::Point<D>& u1 = after.param(n);
    if (n < grid_nodes && u1 != u0) return "grid node " + std::to_string(n) + " moved";
    for (int a = 0; a < D; ++a) {
      if (std::floor(u1[a]) != std::floor(u0[a])) return "node " + std::to_string(n) + " left its parametric cell";
      if (u0[a] == std::floor(u0[a]) && u1[a] != u0[a])
        return "node " + std::to_string(n) + " left its grid plane normal to axis " + std::to_string(a);
    }
    if ((after.x(n) - after.grid().map(u1)).norm() > 1e-12 * (1 + after.x(n).norm()))
      return "node " + std::to_string(n) + " is not at the grid's map of its parameters";
  }
  return "";
}

}  // namespace pillow_test
