#pragma once
/// @file worst_patch.inl
/// Body of optimize_worst_patches() (worst_patch.hpp): the smoother's problem for the shared step
/// (numerics/worst_patch_descent.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "worst_patch.hpp"

namespace pillow {

namespace detail {

/// The patch step's problem under the smoother's rules (worst_patch_descent.hpp's Problem): a free node moves
/// in physical space, a sliding node in parametric space; every element adds the objective's terms over its
/// corners and (3D) centre, and two barriers, each `barrier` times ((b - r) / (r - a))^2 (patch_barrier), so
/// that the sum is +inf wherever SmoothingProblem::edges_long_enough or centroid_in_cell fails:
///  - for each edge, r its length over its floor (SmoothingProblem::edge_floor), a = 1;
///  - when the element keeps its centroid in a home cell, r the centroid's depth in it, a = kCellMargin;
/// b the lesser of 2 (edges) or kCellBarrier (centroids) and r at the patch's start, so that no barrier counts
/// where the patch starts. They keep the minimiser's steps off the floors and the cell faces, where the
/// objective alone leads it and every step would then be refused.
template <int D>
struct SmoothingPatchProblem {
  static constexpr int kEdges = Cube<D>::edges;
  SmoothingProblem<D>& p;
  SmoothObjective objective;
  double barrier = 0;  // set per patch: the worst element's largest corner term at its start
  // Per element of the current patch, at the patch's start: b of each edge, then of its centroid; and for an
  // element with a home cell, the linearised depth in it about the centroid.
  struct Start {
    std::array<double, kEdges + 1> b;
    LinearisedCellDepth<D> linear;
  };
  std::vector<Start> start;

  int element_count() const { return p.mesh->element_count(); }
  int node_count() const { return p.node_count(); }
  double quality(ElementId e) const { return scaled_jacobian<D>(p.corners(e)); }
  const auto& nodes_of(ElementId e) const { return p.mesh->element(e); }
  const auto& elements_of(NodeId n) const { return p.elements_of(n); }
  bool movable(NodeId n) const { return p.free[static_cast<std::size_t>(n)] || p.slide[static_cast<std::size_t>(n)]; }
  bool sliding(NodeId n) const { return p.slide[static_cast<std::size_t>(n)] != 0; }
  void add_variables(NodeId n, std::vector<PatchVariable>& out) const {
    const bool slide = sliding(n);
    const double scale = slide ? p.shortest_parametric_edge(n) : p.shortest_edge(n);
    if (!(scale > 0)) return;
    const unsigned axes = slide ? p.slide[static_cast<std::size_t>(n)] : p.free[static_cast<std::size_t>(n)];
    for (int a = 0; a < D; ++a)
      if (axes >> a & 1) out.push_back({n, a, slide ? p.u[n][a] : p.x[n][a], scale});
  }
  double& coordinate(const PatchVariable& v) { return (sliding(v.node) ? p.u[v.node] : p.x[v.node])[v.axis]; }
  void reached(NodeId n) { p.touch(n); }
  void moved(NodeId n) {
    if (sliding(n)) p.x[n] = p.mesh->grid().map(p.u[n]);
  }
  // The centroid's depth in e's home cell (inf without one). Inverting the cell's map is most of the patch's
  // cost, so for the gradient (not `exact`), away from the cell's faces (at least twice kCellBarrier deep by the
  // map's linearisation at the start, where the barrier is 0), the linearisation gives it.
  double depth(ElementId e, const Start* s, bool exact) const {
    const std::int64_t home = p.home_cell[static_cast<std::size_t>(e)];
    if (home < 0) return std::numeric_limits<double>::infinity();
    const Point<D> m = p.centroid(e);
    if (s && !exact)
      if (const double linear = s->linear(m); linear >= 2 * kCellBarrier) return linear;
    return p.depth_in_cell(m, home);
  }
  // Visits (edge index, r) of element e's edges, each once (from its corner with x_d = 0), then (kEdges, depth).
  template <class Visit>
  void for_each_ratio(ElementId e, const CornerPoints<D>& x, const Start* s, bool exact, Visit&& visit) const {
    const auto& v = p.mesh->element(e);
    const double inf = std::numeric_limits<double>::infinity();
    Cube<D>::for_each_edge([&](int i, int c, int k) {
      const double floor = std::max(p.edge_floor[v[c]], p.edge_floor[v[k]]);
      visit(i, floor > 0 ? (x[k] - x[c]).norm() / floor : inf);
    });
    visit(kEdges, depth(e, s, exact));
  }
  void begin(const std::vector<ElementId>& elements, ElementId worst) {
    const StructuredGrid<D>& grid = p.mesh->grid();
    start.resize(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const ElementId e = elements[i];
      Start& s = start[i];
      for_each_ratio(e, p.corners(e), nullptr, true, [&](int k, double r) {
        s.b[static_cast<std::size_t>(k)] = std::min(r, k < kEdges ? 2.0 : kCellBarrier);
      });
      const std::int64_t home = p.home_cell[static_cast<std::size_t>(e)];
      s.linear = home >= 0 ? LinearisedCellDepth<D>(grid, home, p.centroid(e)) : LinearisedCellDepth<D>();
    }
    barrier = 0;
    const CornerPoints<D> xw = p.corners(worst);
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(xw, c);
      barrier = std::max(barrier, smoothing_term<D>(objective, a, scaled_determinant<D>(a)));
    }
  }
  double element_sum(ElementId e, std::size_t slot, double& low, bool exact) const {
    const double inf = std::numeric_limits<double>::infinity();
    const CornerPoints<D> x = p.corners(e);
    double sum = 0;
    low = inf;
    for (int c = -1; c < Cube<D>::corners; ++c) {
      if (c < 0 && D != 3) continue;
      const Eigen::Matrix<double, D, D> a = c < 0 ? centre_jacobian<D>(x) : corner_jacobian<D>(x, c);
      const double q = scaled_determinant<D>(a);
      if (!(q > 0)) return inf;
      if (c >= 0) low = std::min(low, q);
      sum += smoothing_term<D>(objective, a, q);
    }
    const Start& s = start[slot];
    for_each_ratio(e, x, &s, exact, [&](int i, double r) {
      sum += patch_barrier(r, i < kEdges ? 1 : kCellMargin, s.b[static_cast<std::size_t>(i)], barrier);
    });
    return sum;
  }
  // A sliding node leaving its facet is refused (the objective's evaluations only: the gradient's are not).
  double node_sum(NodeId n, bool exact) const {
    if (exact && sliding(n) && !p.in_own_facet(n, p.u[n])) return std::numeric_limits<double>::infinity();
    return 0.0;
  }
  bool kept(NodeId n) const { return p.centroids_kept(n) && p.edges_long_enough(n); }
};

}  // namespace detail

template <int D>
int optimize_worst_patches(SmoothingProblem<D>& p, const SmoothOptions& opt) {
  detail::SmoothingPatchProblem<D> problem{p, opt.objective, 0.0, {}};
  WorstPatchOptions o;
  o.rings = kPatchRings;
  o.rounds = kPatchRounds;
  o.iterations = kPatchIterations;
  o.gain = kPatchGain;
  o.enough = kOptimizeEnough;
  return descend_worst_patches(problem, o);
}

}  // namespace pillow
