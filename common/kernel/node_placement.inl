#pragma once
/// @file node_placement.inl
/// Bodies of node_placement.hpp: the structured step, validity halvings, the local quality search and the repair of
/// the low elements.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "../numerics/direction_cone.hpp"
#include "../numerics/local_minimizer.hpp"
#include "node_placement.hpp"

namespace pillow {

namespace detail {
/// min(a, b) where a value that is not a number counts as -inf, so that
/// such a corner never counts as valid.
inline double nan_low_min(double a, double b) {
  return std::isnan(b) ? -std::numeric_limits<double>::infinity() : std::min(a, b);
}

/// An element's corners as placement judges them: in physical space and, on
/// a grid that is not the uniform one, in parametric space too (the smaller
/// of the two scaled corner Jacobians counts). Keeping the parametric
/// element valid keeps the parametric cones of later pillows and claim C6
/// meaningful (proofs/jacobian.md).
template <int D>
struct PlacementCorners {
  CornerPoints<D> x, u;
  bool parametric_too = false;
  PlacementCorners(const Mesh<D>& mesh, ElementId e)
      : x(corner_points(mesh, e)), parametric_too(!mesh.grid().uniform()) {
    if (parametric_too)
      for (int c = 0; c < Cube<D>::corners; ++c) u[c] = mesh.param(mesh.element(e)[c]);
  }
  double quality(int c) const {
    const double q = scaled_corner_jacobian<D>(x, c);
    return parametric_too ? nan_low_min(q, scaled_corner_jacobian<D>(u, c)) : q;
  }
  /// A hex's scaled Jacobian at its centre (Verdict's principal axes, claim
  /// C5): a trilinear map can fold inside with every corner positive.
  double centre_quality() const {
    const double q = scaled_determinant<D>(centre_jacobian<D>(x));
    return parametric_too ? nan_low_min(q, scaled_determinant<D>(centre_jacobian<D>(u))) : q;
  }
  /// True when the element has a centre condition beyond its corners' (hexes).
  static constexpr bool has_centre = D == 3;
};

/// One element at the node a search moves, its corner k: PlacementCorners with the column lengths of the corners
/// that move with k (MovingCornerLengths), in each space it judges. A trial position measures the D edges at k
/// alone, each shared by corner k's Jacobian, the neighbour's at its other end and the shortest-edge bound. The
/// qualities are PlacementCorners's, bit for bit.
template <int D>
struct MovingElement {
  PlacementCorners<D> corners;
  int k;
  MovingCornerLengths<D> in_x, in_u;  // physical; parametric (where corners.parametric_too)

  MovingElement(const Mesh<D>& mesh, ElementId e, int corner) : corners(mesh, e), k(corner) {
    in_x.start(corners.x, k);
    if (corners.parametric_too) in_u.start(corners.u, k);
  }
  /// Corner k to physical point x, parametric point p (p used only where parametric_too).
  void move_to(const Point<D>& x, const Point<D>& p) {
    corners.x[k] = x;
    in_x.move(corners.x, k);
    if (corners.parametric_too) {
      corners.u[k] = p;
      in_u.move(corners.u, k);
    }
  }
  /// PlacementCorners::quality of corner k (d < 0) or of corner neighbour(k, d).
  double quality(int d) const {
    const int c = d < 0 ? k : Cube<D>::neighbour(k, d);
    const double q = scaled_determinant<D>(corner_jacobian<D>(corners.x, c), in_x.of(d));
    return corners.parametric_too ? nan_low_min(q, scaled_determinant<D>(corner_jacobian<D>(corners.u, c), in_u.of(d)))
                                  : q;
  }
  /// PlacementCorners::centre_quality.
  double centre_quality() const { return corners.centre_quality(); }
  /// The shortest physical edge at corner k.
  double shortest_edge() const { return in_x.shortest_at_k(); }
};

/// True when every corner's scaled Jacobian, and a hex's at its centre, as
/// PlacementCorners judges them, is at least kMinScaledCorner (placement's
/// idea of a valid element).
template <int D>
bool valid_with_margin(const Mesh<D>& mesh, ElementId e) {
  const PlacementCorners<D> x(mesh, e);
  for (int c = 0; c < Cube<D>::corners; ++c)
    if (!(x.quality(c) >= kMinScaledCorner)) return false;
  if constexpr (PlacementCorners<D>::has_centre) return x.centre_quality() >= kMinScaledCorner;
  return true;
}

/// The lowest scaled corner Jacobian of element e as PlacementCorners judges
/// it (not a number counts as -inf).
template <int D>
double lowest_corner(const Mesh<D>& mesh, ElementId e) {
  const PlacementCorners<D> x(mesh, e);
  double q = std::numeric_limits<double>::infinity();
  for (int c = 0; c < Cube<D>::corners; ++c) q = nan_low_min(q, x.quality(c));
  return q;
}
}  // namespace detail

template <int D>
std::vector<Point<D>> structured_steps(const Mesh<D>& mesh, const std::vector<ElementId>& shrink_set,
                                       const std::vector<Facet>& surface, const SurfaceCones<D>& cones,
                                       const std::vector<unsigned>& cell_fixed) {
  const std::size_t nn = cones.nodes.size();
  auto slot = [&](NodeId n) { return cones.slot(n); };
  // Per node and label g = 2a + side: the summed mean normals of its faces.
  std::vector<Point<D>> group_normal(nn * 2 * D, Point<D>::Zero());
  for (const Facet& f : surface) {
    const Point<D> n = inward_facet_normal(mesh, f.element, f.facet);
    for (NodeId v : mesh.facet_nodes(f.element, f.facet)) group_normal[slot(v) * 2 * D + f.facet] += n;
  }
  for (auto& g : group_normal)
    if (g.norm() > 0) g.normalize();

  std::vector<double> delta(nn * 2 * D, std::numeric_limits<double>::infinity());
  std::vector<double> shortest_edge(nn, std::numeric_limits<double>::infinity());  // of S's edges at the node
  for (ElementId e : shrink_set) {
    const auto& v = mesh.element(e);
    Point<D> centroid = Point<D>::Zero();
    for (NodeId n : v) centroid += mesh.param(n);
    centroid /= Cube<D>::corners;
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const int i = slot(v[c]);
      if (i < 0) continue;
      for (int a = 0; a < D; ++a)
        shortest_edge[i] =
            std::min(shortest_edge[i], (mesh.param(v[Cube<D>::neighbour(c, a)]) - mesh.param(v[c])).norm());
      for (int a = 0; a < D; ++a) {
        // The a-edge at c points to the side opposite c's a-coordinate; the
        // faces of F it enters are labelled (a, that coordinate).
        const int g = Cube<D>::facet(a, Cube<D>::coordinate(c, a));
        const Point<D>& u = group_normal[i * 2 * D + g];
        if (u.norm() == 0) continue;
        // Twice the centroid's offset along u (the edge length for a box).
        // On an element tilted by earlier pillows the offset's components
        // can cancel, leaving a sliver of a layer for a thick element: below
        // kMinStepOfExtent of the a-edge along u, the a-edge counts instead.
        const double offset = 2 * u.dot(centroid - mesh.param(v[c]));
        const double edge = u.dot(mesh.param(v[Cube<D>::neighbour(c, a)]) - mesh.param(v[c]));
        const double extent = offset < kMinStepOfExtent * edge ? edge : offset;
        if (extent > 0) delta[i * 2 * D + g] = std::min(delta[i * 2 * D + g], extent);
      }
    }
  }

  std::vector<Point<D>> out(nn, Point<D>::Zero());
  for (std::size_t i = 0; i < nn; ++i) {
    Point<D> sum = Point<D>::Zero();
    double shortest = std::numeric_limits<double>::infinity();
    for (int g = 0; g < 2 * D; ++g) {
      const double dg = delta[i * 2 * D + g];
      if (!std::isfinite(dg)) continue;
      sum += dg * group_normal[i * 2 * D + g];
      shortest = std::min(shortest, dg);
    }
    auto margin = [&](const Point<D>& u) {
      double m = std::numeric_limits<double>::infinity();
      for (const Point<D>& n : cones.normals[i]) m = std::min(m, u.dot(n));
      return m;
    };
    // The step with the components along the axes outside `free` zeroed,
    // kept inside the cone of valid directions: if it comes closer than
    // kStepConeMargin to a face plane of F (tilted faces of earlier pillows),
    // the cone's best direction replaces it. Returns the step and its margin.
    auto within = [&](unsigned free) {
      Point<D> step = sum;
      for (int a = 0; a < D; ++a)
        if (!(free >> a & 1)) step[a] = 0;
      const double len = step.norm();
      // Zeroing the fixed axes can leave a sliver of a step (faces tilted by
      // earlier pillows): no step at all, as far as the layer's thickness goes.
      const double reach = std::isfinite(shortest) ? shortest : shortest_edge[i];
      const bool too_short = !(len >= kMinStepOfExtent * reach);
      if (too_short || margin(step / len) < kStepConeMargin) {
        const ConeCentre<D> c = cone_centre<D>(cones.normals[i], free);
        // The cone's direction is not the groups' normals: a group's extent
        // along its own tilted normal can be a sliver where the elements are
        // not; the validity halvings of step 2 shorten a step that is too long.
        const double size = std::max(too_short ? reach : std::min(len, shortest), kMinStepOfExtent * shortest_edge[i]);
        if (too_short || c.margin > margin(step / len)) step = (std::isfinite(size) ? size : 0.0) * c.direction;
      }
      const double l = step.norm();
      return std::make_pair(step, l > 0 ? margin(step / l) : -1.0);
    };
    // Prefer a step that keeps the duplicate on the grid planes its
    // shrink-set elements' cells share (claim C6); give that up only where it
    // leaves no valid direction (proofs/geometry.md).
    const unsigned free = cones.free_axes[i];
    const auto kept = within(free & ~cell_fixed[i]);
    out[i] = kept.second >= kMinConeMargin ? kept.first : within(free).first;
  }
  return out;
}

template <int D>
std::vector<unsigned> cell_fixed_axes(const Mesh<D>& mesh, const std::vector<ElementId>& shrink_set,
                                      const SurfaceCones<D>& cones) {
  std::vector<unsigned> out(cones.nodes.size(), 0);
  for (std::size_t i = 0; i < cones.nodes.size(); ++i) {
    Index<D> lo, hi;
    lo.fill(std::numeric_limits<int>::min());
    hi.fill(std::numeric_limits<int>::max());
    for (ElementId e : mesh.elements_of_node(cones.nodes[i])) {
      if (!std::binary_search(shrink_set.begin(), shrink_set.end(), e)) continue;
      const Index<D> c = mesh.grid().cell_index(mesh.info(e).cell);
      for (int a = 0; a < D; ++a) {
        lo[a] = std::max(lo[a], c[a]);
        hi[a] = std::min(hi[a], c[a] + 1);
      }
    }
    for (int a = 0; a < D; ++a)
      if (lo[a] >= hi[a]) out[i] |= 1u << a;
  }
  return out;
}

template <int D>
int place_duplicates(Mesh<D>& mesh, std::vector<Duplicate<D>>& dups, const std::vector<ElementId>& affected,
                     const PlacementOptions& opt) {
  std::vector<int> dup_of_node;  // copy node -> index in dups (dense over new nodes)
  const NodeId first_copy = dups.empty() ? 0 : dups.front().copy;
  dup_of_node.assign(dups.empty() ? 0 : static_cast<std::size_t>(dups.back().copy - first_copy + 1), -1);
  for (int i = 0; i < static_cast<int>(dups.size()); ++i) dup_of_node[dups[i].copy - first_copy] = i;
  auto index_of = [&](NodeId n) {
    return n >= first_copy && n - first_copy < static_cast<NodeId>(dup_of_node.size()) ? dup_of_node[n - first_copy]
                                                                                       : -1;
  };
  auto put = [&](Duplicate<D>& dp) { mesh.place(dp.copy, mesh.param(dp.original) + dp.rho * dp.step); };

  for (auto& dp : dups) put(dp);

  // 2. validity: halve the steps around any element below the corner margin.
  std::vector<ElementId> bad = affected;
  bool all_valid = false;
  for (int round = 0; round < opt.max_halvings && !bad.empty(); ++round) {
    std::vector<ElementId> next;
    Marks touched;
    for (ElementId e : bad) {
      if (detail::valid_with_margin(mesh, e)) continue;
      next.push_back(e);
      for (NodeId n : mesh.element(e)) {
        const int i = index_of(n);
        if (i >= 0 && touched.insert(i)) {
          dups[i].rho *= 0.5;
          put(dups[i]);
        }
      }
    }
    if (next.empty()) {
      all_valid = true;
      break;
    }
    // Elements around moved duplicates must be re-checked too.
    bad.clear();
    for (int i : touched.members())
      for (ElementId e : mesh.elements_of_node(dups[i].copy)) bad.push_back(e);
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  }

  // The elements at a duplicate, copied once per duplicate; a trial position
  // only overwrites the duplicate's corner in the copies (and the lengths of
  // its edges), once for both the admissibility and the qualities at it.
  // `scale` is the shortest parametric edge at the duplicate (the search's
  // step size).
  std::vector<detail::MovingElement<D>> moving;
  Point<D> trial = Point<D>::Constant(std::numeric_limits<double>::quiet_NaN());  // where `moving` has the node
  const double inf = std::numeric_limits<double>::infinity();
  const StructuredGrid<D>& grid = mesh.grid();
  double scale = inf;
  // Per moving hex, the lowest centre quality the search may leave: the
  // margin, or the start's where the start is below it (an element the
  // halvings and the untangling left there), so that a centre below the
  // margin bounds the search without blocking it.
  std::vector<double> centre_floor, centre_start;
  auto gather = [&](NodeId node) {
    moving.clear();
    trial = Point<D>::Constant(std::numeric_limits<double>::quiet_NaN());  // the first move_to maps the node
    centre_floor.clear();
    centre_start.clear();
    scale = inf;
    for (ElementId e : mesh.elements_of_node(node)) {
      const auto& v = mesh.element(e);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), node) - v.begin());
      moving.emplace_back(mesh, e, k);
      if constexpr (detail::PlacementCorners<D>::has_centre) {
        centre_start.push_back(moving.back().centre_quality());
        centre_floor.push_back(detail::nan_low_min(kMinScaledCorner, centre_start.back()));
      }
      for (int d = 0; d < D; ++d)
        scale = std::min(scale, (mesh.param(v[Cube<D>::neighbour(k, d)]) - mesh.param(node)).norm());
    }
  };
  // Calls f(q, false, corner_floor) on every moving corner's quality with
  // the duplicate at p, and f(q, true, floor) on a moving hex's centre (floor:
  // centre_floor); stops when f returns false. corner_floor is
  // kMinScaledCorner but in step 4 with opt.repair_keeps_lowest.
  double corner_floor = kMinScaledCorner;
  // The node `gather` took to p in every copy (nothing where it is there already, bit for bit).
  auto move_to = [&](const Point<D>& p) {
    if (std::memcmp(p.data(), trial.data(), sizeof(double) * D) == 0) return;
    trial = p;
    const Point<D> x = grid.map(p);
    for (auto& m : moving) m.move_to(x, p);
  };
  auto for_each_moving = [&](const Point<D>& p, auto&& f) {
    move_to(p);
    for (std::size_t j = 0; j < moving.size(); ++j) {
      const detail::MovingElement<D>& m = moving[j];
      for (int d = -1; d < D; ++d)
        if (!f(m.quality(d), false, corner_floor)) return;
      if constexpr (detail::PlacementCorners<D>::has_centre)
        if (!f(m.centre_quality(), true, centre_floor[j])) return;
    }
  };

  // The shortest physical edge at the node `gather` took, with the node at p:
  // the scaled Jacobian normalises edges away, so the searches bound it
  // from below themselves (claim C1).
  auto shortest_edge = [&](const Point<D>& p) {
    move_to(p);
    double m = inf;
    for (const auto& e : moving) m = std::min(m, e.shortest_edge());
    return m;
  };
  // Sum of (1/q)^8 over the moving corners with the node `gather` took at p,
  // +inf where a corner falls below kMinScaledCorner, a moving hex's centre
  // below centre_floor, or `admissible(p)` is false (steps 3 and 4).
  auto inverse_power_sum = [&](const Point<D>& p, auto&& admissible) {
    if (!admissible(p)) return inf;
    double sum = 0;
    bool valid = true;
    for_each_moving(p, [&](double q, bool centre, double floor) {
      if (!(q >= floor)) return valid = false;
      if (!centre) sum += inverse_power(q);  // the centre bounds the search, the corners steer it
      return true;
    });
    return valid ? sum : inf;
  };

  // A node steps 2b and 4 move beyond step 3's: an earlier pillow's node
  // moves along the axes on whose grid planes it does not lie, inside its
  // parametric cell (claim C6); any of them keeps every edge at it at least
  // kMinEdgeKept of its shortest edge when it was taken.
  struct MovableNode {
    NodeId node = -1;
    unsigned free = 0;
    int dup = -1;     ///< index in dups, or -1 for an earlier pillow's node
    Index<D> cell{};  ///< an earlier node's parametric cell (floor of its coordinates)
    double edge_floor = 0;
  };
  auto movable = [&](NodeId n) {
    MovableNode m;
    m.node = n;
    m.dup = index_of(n);
    if (m.dup >= 0) {
      m.free = dups[m.dup].free_axes;
    } else {
      const Point<D>& u = mesh.param(n);
      for (int a = 0; a < D; ++a) {
        m.cell[a] = static_cast<int>(std::floor(u[a]));
        if (u[a] != m.cell[a]) m.free |= 1u << a;
      }
    }
    gather(n);
    // Step 5 (repair_keeps_lowest) may not shorten the shortest edge at a node
    // at all: it comes after every pillow, and what each of those halved
    // stays halved (claim C1 bounds edges from below, proofs/jacobian.md).
    m.edge_floor = (opt.repair_keeps_lowest ? 1.0 : kMinEdgeKept) * shortest_edge(mesh.param(n));
    return m;
  };
  auto admissible = [&](const MovableNode& m, const Point<D>& p) {
    if (shortest_edge(p) < m.edge_floor) return false;
    if (m.dup >= 0) {
      const Duplicate<D>& dp = dups[m.dup];
      return (p - mesh.param(dp.original)).norm() >= kMinStepKept * dp.rho * dp.step.norm();
    }
    for (int a = 0; a < D; ++a)
      if (std::floor(p[a]) != m.cell[a]) return false;
    return true;
  };
  // The nodes, other than the grid's, of the affected elements that
  // `select` picks: this pillow's duplicates and earlier pillows' nodes.
  auto movable_nodes = [&](auto&& select) {
    std::vector<NodeId> nodes;
    for (ElementId e : affected)
      if (select(e))
        for (NodeId n : mesh.element(e))
          if (!mesh.is_original_node(n)) nodes.push_back(n);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    std::vector<MovableNode> out;
    for (NodeId n : nodes) out.push_back(movable(n));
    return out;
  };

  // 2b. untangling: where the halvings ran out (a direction that is wrong
  //     in physical or parametric space stays wrong at any length), each
  //     duplicate of an element still below the margin minimises the sum of
  //     (kUntangleTarget - q)^2 over its moving corners and moving hex centres
  //     below the target, a finite objective that an invalid start can descend;
  //     then the earlier pillows' nodes of those elements do, where they still
  //     are below the margin (a configuration this pillow's duplicates alone
  //     cannot repair, e.g. one step 4 of an earlier pillow left).
  if (!all_valid && !bad.empty()) {
    auto untangle_objective = [&](const Point<D>& p, double penalty) {
      double sum = penalty;
      for_each_moving(p, [&](double q, bool, double) {
        const double gap = std::isnan(q) ? 2.0 : std::max(0.0, kUntangleTarget - q);
        sum += gap * gap;
        return true;
      });
      return sum;
    };
    std::vector<char> stuck(dups.size(), 0);
    for (ElementId e : affected)
      if (!detail::valid_with_margin(mesh, e))
        for (NodeId n : mesh.element(e))
          if (const int i = index_of(n); i >= 0) stuck[static_cast<std::size_t>(i)] = 1;
    for (int sweep = 0; sweep < opt.search_sweeps; ++sweep)
      for (std::size_t i = 0; i < dups.size(); ++i) {
        if (!stuck[i]) continue;
        Duplicate<D>& dp = dups[i];
        gather(dp.copy);
        const Point<D> origin = mesh.param(dp.original);
        auto objective = [&](const Point<D>& p) {
          return untangle_objective(p, (p - origin).norm() < kMinStepKept * dp.rho * dp.step.norm() ? 1.0 : 0.0);
        };
        const Point<D> start = mesh.param(dp.copy);
        const double f0 = objective(start);
        if (f0 == 0) continue;
        const LocalMinimum<D> best = minimize_locally<D>(start, f0, dp.free_axes, scale, objective, opt.search);
        mesh.place(dp.copy, best.p);
      }
    std::vector<MovableNode> earlier = movable_nodes([&](ElementId e) { return !detail::valid_with_margin(mesh, e); });
    std::erase_if(earlier, [](const MovableNode& m) { return m.dup >= 0; });
    for (int sweep = 0; sweep < opt.search_sweeps; ++sweep)
      for (const MovableNode& m : earlier) {
        gather(m.node);
        auto objective = [&](const Point<D>& p) { return admissible(m, p) ? untangle_objective(p, 0.0) : inf; };
        const Point<D> start = mesh.param(m.node);
        const double f0 = objective(start);
        if (f0 == 0 || !std::isfinite(f0)) continue;
        const LocalMinimum<D> best = minimize_locally<D>(start, f0, m.free, scale, objective, opt.search);
        mesh.place(m.node, best.p);
      }
  }

  // 3. local quality search: each duplicate in turn minimises the sum of
  //    (1/q)^8 over the corners that move with it (its own
  //    and its edge neighbours', q the scaled corner Jacobian as
  //    PlacementCorners judges it), with +inf below kMinScaledCorner (a moving
  //    hex's centre: below centre_floor), so the search never leaves a valid
  //    placement. The high exponent makes the sum
  //    a smooth stand-in for the minimum that still improves every corner,
  //    which leaves later pillows better elements to cut (proofs/jacobian.md).
  // Per duplicate, the shortest edge the searches may leave at it:
  // kMinEdgeKept of its shortest edge where steps 1-2 put it.
  std::vector<double> edge_floor(dups.size(), -1.0);
  for (int sweep = 0; sweep < opt.search_sweeps; ++sweep)
    for (std::size_t i = 0; i < dups.size(); ++i) {
      const Duplicate<D>& dp = dups[i];
      gather(dp.copy);
      const Point<D> start = mesh.param(dp.copy);
      if (edge_floor[i] < 0) edge_floor[i] = kMinEdgeKept * shortest_edge(start);
      // The scaled Jacobian does not see thickness: a pillow element squashed
      // flat keeps perfect corners. The search may not bring the duplicate
      // closer to its original than kMinStepKept of where steps 1 and 2 put
      // it, nor shorten an edge at it below edge_floor (C1, proofs/jacobian.md).
      const Point<D> origin = mesh.param(dp.original);
      const double min_distance = kMinStepKept * dp.rho * dp.step.norm();
      auto admissible = [&](const Point<D>& p) {
        return (p - origin).norm() >= min_distance && shortest_edge(p) >= edge_floor[i];
      };
      auto objective = [&](const Point<D>& p) { return inverse_power_sum(p, admissible); };
      const double f0 = objective(start);
      // The objective no larger than if every moving corner had
      // kSearchEnough: nothing worth the search.
      const double enough = static_cast<double>(moving.size() * (D + 1)) * inverse_power(kSearchEnough);
      if (!std::isfinite(f0) || f0 <= enough) continue;
      const LocalMinimum<D> best = minimize_locally<D>(start, f0, dp.free_axes, scale, objective, opt.search);
      mesh.place(dp.copy, best.p);
    }

  // 4. repair of the low elements: the duplicates of step 3 each moved with
  //    the others fixed, and the nodes of earlier pillows (the original nodes
  //    of F among them) not at all, which is what bounds the worst elements
  //    (proofs/jacobian.md). Every node but the grid's of an affected element
  //    whose lowest scaled corner Jacobian is below kRepairBelow takes
  //    opt.repair_sweeps more sweeps of step 3's search (MovableNode: where
  //    each may go).
  if (opt.repair_sweeps > 0) {
    const std::vector<MovableNode> low =
        movable_nodes([&](ElementId e) { return detail::lowest_corner(mesh, e) < kRepairBelow; });
    LocalMinimizerOptions repair_search = opt.search;
    repair_search.iterations = opt.repair_iterations;
    for (int sweep = 0; sweep < opt.repair_sweeps; ++sweep)
      for (const MovableNode& m : low) {
        gather(m.node);
        auto objective = [&](const Point<D>& p) {
          return inverse_power_sum(p, [&](const Point<D>& q) { return admissible(m, q); });
        };
        const Point<D> start = mesh.param(m.node);
        // Nothing to repair where every corner moving with the node is
        // already at kRepairBelow (a sweep before lifted them).
        double lowest = inf;
        for_each_moving(start, [&](double q, bool centre, double) {
          if (!centre) lowest = detail::nan_low_min(lowest, q);
          return true;
        });
        if (!(lowest < kRepairBelow)) continue;
        // With repair_keeps_lowest, no corner moving with the node may fall
        // below the lowest of them at the start, nor a moving hex's centre
        // below that or its own start (step 5: neither the mesh's lowest
        // corner nor its lowest corner-or-centre value can fall).
        if (opt.repair_keeps_lowest) {
          corner_floor = std::max(kMinScaledCorner, lowest);
          for (std::size_t j = 0; j < centre_floor.size(); ++j)
            centre_floor[j] = std::max(centre_floor[j], detail::nan_low_min(corner_floor, centre_start[j]));
        }
        const double f0 = objective(start);
        if (std::isfinite(f0)) {
          const LocalMinimum<D> best = minimize_locally<D>(start, f0, m.free, scale, objective, repair_search);
          mesh.place(m.node, best.p);
        }
        corner_floor = kMinScaledCorner;
      }
  }

  int invalid = 0;
  for (ElementId e : affected) invalid += !detail::valid_with_margin(mesh, e);
  return invalid;
}

template <int D>
int repair_low_elements(Mesh<D>& mesh, const PlacementOptions& opt) {
  const NodeId grid_nodes = mesh.original_node_count();
  std::vector<ElementId> low;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const auto& v = mesh.element(e);
    // An element of the grid's nodes only has nothing to move (and is an untouched cell).
    if (std::all_of(v.begin(), v.end(), [&](NodeId n) { return n < grid_nodes; })) continue;
    if (detail::lowest_corner(mesh, e) < kRepairBelow) low.push_back(e);
  }
  if (low.empty()) return 0;
  PlacementOptions o = opt;
  o.repair_keeps_lowest = true;
  std::vector<Duplicate<D>> none;  // every node is an earlier pillow's: step 4 alone
  return place_duplicates<D>(mesh, none, low, o);
}

}  // namespace pillow
