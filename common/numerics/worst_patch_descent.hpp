#pragma once
/// @file worst_patch_descent.hpp
/// Lift a mesh's worst element by moving the nodes around it together: the
/// movable nodes within a few rings of the worst element descend, jointly, by
/// limited-memory BFGS (limited_memory_bfgs.hpp), an objective summed over
/// the elements at them; then the next worst element's patch, and so on.
/// Moving one node at a time stops where lifting the worst corner needs two
/// neighbours to move at once (a thin transition element whose two long
/// edges at a corner come close to parallel); moving them jointly does not.
///
/// The step is shared by smoothing (smooth/worst_patch.hpp: physical
/// positions, the smoother's rules) and placement (kernel/placement_patch.hpp:
/// parametric positions, placement's rules); each supplies a Problem that says
/// which nodes move, along which coordinates, and what every element and node
/// adds to the objective. Duck-typed, so that this layer sees no mesh:
///
///     int element_count() const;
///     int node_count() const;
///     double quality(std::int32_t e) const;              // what the step lifts: +inf, never chosen
///     const auto& nodes_of(std::int32_t e) const;         // e's nodes
///     const auto& elements_of(std::int32_t n) const;      // the elements at node n
///     bool movable(std::int32_t n) const;
///     void add_variables(std::int32_t n, std::vector<PatchVariable>& out) const;  // n's, consecutive
///     double& coordinate(const PatchVariable& v);
///     void moved(std::int32_t n);                         // after n's coordinates changed
///     void begin(const std::vector<std::int32_t>& elements, std::int32_t worst);  // the patch's start
///     double element_sum(std::int32_t e, std::size_t slot, double& low, bool exact) const;
///     double node_sum(std::int32_t n, bool exact) const;
///     bool kept(std::int32_t n) const;                    // every rule holds at n, checked exactly
///
/// and, optionally,
///
///     void gradient(const std::vector<PatchVariable>& vars, Eigen::VectorXd& g);  // d objective / d vars
///     void reached(std::int32_t n);  // every node a patch's rings reach, movable or not, once per patch
///
/// the objective's gradient at the current coordinates, g[v] = d f / d z_v with z_v the variable in units of
/// its scale. Without it the step differentiates by one-sided finite differences, 1 + 2 k evaluations of the
/// terms at a node with k variables; with it, the differences take over only where a descent on it ends
/// before its iterations (below).
///
/// element_sum is +inf where e is not acceptable, and sets `low` to e's
/// quality (the least corner's) where it is finite; `slot` is e's place in
/// the list `begin` was given, so that the problem can keep per-element
/// start data; `exact` is false for the gradient's evaluations, where the
/// problem may approximate (the objective, which accepts or refuses every
/// step, is always exact). node_sum adds n's own terms (+inf where n left
/// its region).
///
/// @post no element's quality falls below the least quality of its patch
///       where the patch started, so the mesh's minimum never falls.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "limited_memory_bfgs.hpp"

namespace pillow {

/// One variable of a patch: coordinate `axis` of node `node`, in units of `scale` from `origin`.
struct PatchVariable {
  std::int32_t node;
  int axis;
  double origin, scale;
};

struct WorstPatchOptions {
  int rings = 2;          ///< rings of elements around the worst element whose movable nodes move
  int rounds = 64;        ///< patches at most, one per round, each around the worst element left
  int iterations = 200;   ///< L-BFGS iterations per patch
  double gain = 1e-4;     ///< a patch that lifts its minimum by less fails; the step stops when the worst's fails
  double enough = 0.98;   ///< the step stops when the worst element's quality is at least this
};

/// The step of the finite differences (in each variable's scale), and so of a gradient that mimics them at walls.
inline constexpr double kPatchDifferenceStep = 1e-7;

/// The barrier that keeps a descent off a wall: weight * ((b - r) / (r - a))^2 for r in (a, b), 0 from b
/// up (so none counts where a patch starts, with b at most the start's r), +inf below a, and at a unless b = a
/// (a hard wall where the start already touches it).
inline double patch_barrier(double r, double a, double b, double weight) {
  if (r >= b && r >= a) return 0.0;
  if (!(r > a)) return std::numeric_limits<double>::infinity();
  const double t = (b - r) / (r - a);
  return weight * t * t;
}

/// d patch_barrier / d r (0 from b up and, where the barrier is +inf, below a).
inline double patch_barrier_slope(double r, double a, double b, double weight) {
  if (r >= b || !(r > a)) return 0.0;
  const double t = (b - r) / (r - a);
  return -2 * weight * t * (b - a) / ((r - a) * (r - a));
}

namespace detail {

/// The movable nodes within `rings` rings of element e (the nodes of e, then those of every element at them,
/// and so on), each once, in the order found; every node within the rings, movable or not, goes to p.reached()
/// where the problem has it; `seen` (per node, all 0) is left all 0.
template <class Problem>
std::vector<std::int32_t> worst_patch_nodes(Problem& p, std::int32_t e, int rings, std::vector<char>& seen) {
  std::vector<std::int32_t> all;
  for (std::int32_t n : p.nodes_of(e))
    if (!seen[static_cast<std::size_t>(n)]) {
      seen[static_cast<std::size_t>(n)] = 1;
      all.push_back(n);
    }
  for (std::size_t begin = 0, r = 0; r < static_cast<std::size_t>(rings); ++r) {
    const std::size_t end = all.size();
    for (std::size_t i = begin; i < end; ++i)
      for (std::int32_t f : p.elements_of(all[i]))
        for (std::int32_t m : p.nodes_of(f))
          if (!seen[static_cast<std::size_t>(m)]) {
            seen[static_cast<std::size_t>(m)] = 1;
            all.push_back(m);
          }
    begin = end;
  }
  std::vector<std::int32_t> movable;
  for (std::int32_t n : all) {
    if constexpr (requires(Problem & q) { q.reached(n); }) p.reached(n);
    seen[static_cast<std::size_t>(n)] = 0;
    if (p.movable(n)) movable.push_back(n);
  }
  return movable;
}

}  // namespace detail

/// The step (file comment).
/// @param p    the problem; its coordinates are where the step starts, and where it leaves them.
/// @return patches that lifted their minimum by opt.gain or more.
template <class Problem>
int descend_worst_patches(Problem& p, const WorstPatchOptions& opt) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto count = static_cast<std::size_t>(p.element_count());
  std::vector<double> quality(count);
  for (std::size_t e = 0; e < count; ++e) quality[e] = p.quality(static_cast<std::int32_t>(e));
  std::vector<char> seen(static_cast<std::size_t>(p.node_count()), 0), failed(count, 0);
  std::vector<std::int32_t> slot(count, -1);  // per element: its place in the current patch's list, or -1
  int improved = 0;
  for (int round = 0; round < opt.rounds && count > 0; ++round) {
    const auto worst = static_cast<std::int32_t>(std::min_element(quality.begin(), quality.end()) - quality.begin());
    if (failed[static_cast<std::size_t>(worst)] || !(quality[static_cast<std::size_t>(worst)] < opt.enough)) break;
    const std::vector<std::int32_t> nodes = detail::worst_patch_nodes(p, worst, opt.rings, seen);
    std::vector<PatchVariable> vars;
    std::vector<std::int32_t> elements;  // every element at a movable node of the patch
    for (std::int32_t n : nodes) {
      const std::size_t before = vars.size();
      p.add_variables(n, vars);
      if (vars.size() == before) continue;
      for (std::int32_t e : p.elements_of(n))
        if (slot[static_cast<std::size_t>(e)] < 0) {
          slot[static_cast<std::size_t>(e)] = static_cast<std::int32_t>(elements.size());
          elements.push_back(e);
        }
    }
    p.begin(elements, worst);
    double bound = inf;  // the patch's minimum, which no accepted iterate lowers
    for (std::int32_t e : elements) bound = std::min(bound, quality[static_cast<std::size_t>(e)]);
    auto slot_of = [&](std::int32_t e) { return static_cast<std::size_t>(slot[static_cast<std::size_t>(e)]); };
    // Puts the patch at z, then tells the problem which nodes moved.
    auto put = [&](const Eigen::VectorXd& z) {
      for (std::size_t v = 0; v < vars.size(); ++v)
        p.coordinate(vars[v]) = vars[v].origin + vars[v].scale * z[static_cast<Eigen::Index>(v)];
      for (std::size_t v = 0; v < vars.size(); ++v)
        if (v + 1 == vars.size() || vars[v + 1].node != vars[v].node) p.moved(vars[v].node);
    };
    // The patch's objective at z: +inf where a node's or an element's terms are, or a quality falls below `bound`.
    auto objective = [&](const Eigen::VectorXd& z) {
      put(z);
      double sum = 0, low = inf;
      for (std::int32_t n : nodes) {
        sum += p.node_sum(n, true);
        if (!std::isfinite(sum)) return inf;
      }
      for (std::int32_t e : elements) {
        sum += p.element_sum(e, slot_of(e), low, true);
        if (!(low >= bound)) return inf;
      }
      return sum;
    };
    // The problem's own gradient where it has one; otherwise one-sided finite differences, each over the terms of the
    // variable's node only (no other term depends on it): the descending side's slope, 0 where neither side descends or
    // a side is not finite (a constraint is active). One-sided, since the objective bends: where a node sliding in
    // parametric space crosses a grid line (its position is the grid's map of its parameters) and where a barrier
    // starts; a central difference at a bend averages two slopes and may point uphill on both sides (on random 10 % of
    // the spherical shell, central differences stopped smoothing's first patch at once: 0.332, against 0.379
    // one-sided).
    auto differences = [&](const Eigen::VectorXd& z) {
      constexpr double h = kPatchDifferenceStep;
      put(z);
      Eigen::VectorXd g(z.size());
      for (std::size_t v = 0; v < vars.size();) {
        const std::int32_t n = vars[v].node;
        auto local = [&]() {
          p.moved(n);
          double sum = p.node_sum(n, false), low = 0;
          for (std::int32_t e : p.elements_of(n)) sum += p.element_sum(e, slot_of(e), low, false);
          return sum;
        };
        const double here = local();
        for (; v < vars.size() && vars[v].node == n; ++v) {
          double& value = p.coordinate(vars[v]);
          const double at = value, step = h * vars[v].scale;
          value = at + step;
          const double plus = local();
          value = at - step;
          const double minus = local();
          value = at;
          double slope = 0;
          if (std::isfinite(plus) && std::isfinite(minus)) {
            const double up = (plus - here) / h, down = (here - minus) / h;
            slope = up < 0 ? up : down > 0 ? down : 0;
          }
          g[static_cast<Eigen::Index>(v)] = slope;
        }
        p.moved(n);
      }
      return g;
    };
    Eigen::VectorXd z = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(vars.size()));
    const double f0 = objective(z);
    LimitedMemoryBfgsOptions lo;
    lo.iterations = opt.iterations;
    if constexpr (requires(Eigen::VectorXd& g) { p.gradient(vars, g); }) {
      int evaluations = 0;
      auto gradient = [&](const Eigen::VectorXd& at) {
        ++evaluations;
        put(at);
        Eigen::VectorXd g(at.size());
        p.gradient(vars, g);
        return g;
      };
      const double f = std::isfinite(f0) ? minimize_limited_memory_bfgs(z, f0, objective, gradient, lo) : f0;
      // A descent on the analytic gradient that ends before its iterations ran into a wall no variable's slope
      // knows of (a corner tied with the patch's minimum, which no iterate may lower): the differences, whose
      // slope is 0 for a variable one of whose sides is not finite, go on from there for the iterations left.
      if (std::isfinite(f) && evaluations <= lo.iterations) {
        lo.iterations -= evaluations - 1;
        minimize_limited_memory_bfgs(z, f, objective, differences, lo);
      }
    } else if (std::isfinite(f0)) {
      minimize_limited_memory_bfgs(z, f0, objective, differences, lo);
    }
    put(z);  // the last accepted iterate (z = 0, where the patch was, when none)
    for (std::int32_t n : nodes)
      if (!p.kept(n)) {  // cannot happen (the objective is +inf there): no move
        z.setZero();
        put(z);
        break;
      }
    double after = inf;
    for (std::int32_t e : elements) {
      quality[static_cast<std::size_t>(e)] = p.quality(e);
      after = std::min(after, quality[static_cast<std::size_t>(e)]);
    }
    for (std::int32_t e : elements) slot[static_cast<std::size_t>(e)] = -1;
    if (after - bound >= opt.gain)
      ++improved;
    else
      failed[static_cast<std::size_t>(worst)] = 1;
  }
  return improved;
}

}  // namespace pillow
