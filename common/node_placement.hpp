#pragma once
/// @file node_placement.hpp
/// Where the duplicate of each node of F goes (SPEC §3 "Node placement"; the
/// thesis left geometry to Cubit). Argument and limits: proofs/jacobian.md.
///
/// Work is in parametric (index) space, where original cell c is [c, c+1]^D:
///  1. Structured guess. A node n of F has, per axis a, at most one inward
///     sign s_a among the faces of F around it (F is saddle-free). Its
///     duplicate is n + rho * sum_a s_a * delta_a(n) * e_a, where delta_a(n) is
///     the shortest a-extent of the shrink-set edges leaving n inward along a,
///     and rho = 1/2, which halves every Ω_URZ element exactly. Components
///     normal to a domain-boundary plane that F does not cover are zero, so
///     such duplicates slide within the boundary.
///  2. Validity. Every element around a duplicate is checked at all 2^D
///     corners in physical space; where one is not positive, rho of its
///     duplicates is halved, until all are (a small enough step inside the
///     cone of valid directions is valid, SPEC §1 "Saddle condition").
///  3. Local max–min search. Node by node, rho is rescaled when that raises
///     the minimum scaled Jacobian of the elements around the duplicate and
///     keeps every corner positive.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "element_marks.hpp"
#include "mesh.hpp"
#include "quality/element_quality.hpp"

namespace pillow {

struct PlacementOptions {
  double rho = 0.5;          ///< structured step as a fraction of delta_a(n)
  int max_halvings = 60;     ///< validity loop bound
  int search_sweeps = 2;     ///< max–min sweeps (0: structured guess only)
};

/// One duplicated node of F.
template <int D>
struct Duplicate {
  NodeId original = -1;
  NodeId copy = -1;
  Point<D> step = Point<D>::Zero();  ///< parametric displacement at rho = 1
  double rho = 0.5;
};

namespace detail {
template <int D>
double min_quality_around(const Mesh<D>& mesh, NodeId n) {
  double q = std::numeric_limits<double>::infinity();
  for (ElementId e : mesh.elements_of_node(n)) q = std::min(q, element_scaled_jacobian(mesh, e));
  return q;
}
template <int D>
bool all_corners_positive(const Mesh<D>& mesh, ElementId e) {
  return nonpositive_corners<D>(corner_points(mesh, e)) == 0;
}
}  // namespace detail

/// Place the duplicates of one pillow.
/// @param dups      the duplicates, with `step` and `rho` set (step 1 above).
/// @param affected  every element holding a duplicate node.
/// @post each duplicate sits at original + rho * step (parametric); returns
///       the number of affected elements left with a non-positive corner
///       (0 unless no valid step exists, which saddle-free F excludes).
template <int D>
int place_duplicates(Mesh<D>& mesh, std::vector<Duplicate<D>>& dups, const std::vector<ElementId>& affected,
                     const PlacementOptions& opt) {
  std::vector<int> dup_of_node;  // copy node -> index in dups (dense over new nodes)
  const NodeId first_copy = dups.empty() ? 0 : dups.front().copy;
  dup_of_node.assign(dups.empty() ? 0 : static_cast<std::size_t>(dups.back().copy - first_copy + 1), -1);
  for (int i = 0; i < static_cast<int>(dups.size()); ++i) dup_of_node[dups[i].copy - first_copy] = i;
  auto index_of = [&](NodeId n) { return n >= first_copy && n - first_copy < static_cast<NodeId>(dup_of_node.size()) ? dup_of_node[n - first_copy] : -1; };
  auto put = [&](Duplicate<D>& dp) { mesh.place(dp.copy, mesh.param(dp.original) + dp.rho * dp.step); };

  for (auto& dp : dups) put(dp);

  // 2. validity: halve the steps around any element with a non-positive corner.
  std::vector<ElementId> bad = affected;
  for (int round = 0; round < opt.max_halvings && !bad.empty(); ++round) {
    std::vector<ElementId> next;
    Marks touched;
    for (ElementId e : bad) {
      if (detail::all_corners_positive(mesh, e)) continue;
      next.push_back(e);
      for (NodeId n : mesh.element(e)) {
        const int i = index_of(n);
        if (i >= 0 && touched.insert(i)) {
          dups[i].rho *= 0.5;
          put(dups[i]);
        }
      }
    }
    if (next.empty()) break;
    // Elements around moved duplicates must be re-checked too.
    Marks recheck;
    for (int i : touched.members())
      for (ElementId e : mesh.elements_of_node(dups[i].copy)) recheck.insert(e);
    bad = recheck.sorted();
  }

  // 3. local max–min search along each duplicate's step.
  static constexpr double factors[] = {0.5, 0.75, 1.25, 1.5};
  for (int sweep = 0; sweep < opt.search_sweeps; ++sweep)
    for (auto& dp : dups) {
      double best = detail::min_quality_around(mesh, dp.copy);
      const double rho0 = dp.rho;
      double best_rho = rho0;
      for (double f : factors) {
        const double r = std::min(rho0 * f, opt.rho * 1.5);
        dp.rho = r;
        put(dp);
        bool valid = true;
        for (ElementId e : mesh.elements_of_node(dp.copy)) valid = valid && detail::all_corners_positive(mesh, e);
        const double q = detail::min_quality_around(mesh, dp.copy);
        if (valid && q > best + 1e-12) {
          best = q;
          best_rho = r;
        }
      }
      dp.rho = best_rho;
      put(dp);
    }

  int invalid = 0;
  for (ElementId e : affected) invalid += !detail::all_corners_positive(mesh, e);
  return invalid;
}

}  // namespace pillow
