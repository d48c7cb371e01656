#pragma once
/// @file pairing_rule.inl
/// Body of pairing_rule() (pairing_rule.hpp): claim C3.

#include "../numerics/union_find.hpp"
#include "pairing_rule.hpp"

namespace pillow::check {

namespace detail {
/// Sorted node set of facet f of e.
template <int D>
std::array<NodeId, Cube<D>::corners_per_facet> facet_key(const Mesh<D>& mesh, ElementId e, int f) {
  auto k = mesh.facet_nodes(e, f);
  std::sort(k.begin(), k.end());
  return k;
}
/// The other element holding facet f of e, found from node sets alone (not Mesh::across), or -1.
template <int D>
ElementId other_side(const Mesh<D>& mesh, ElementId e, int f) {
  const auto key = facet_key(mesh, e, f);
  for (ElementId o : mesh.elements_of_node(key[0])) {
    if (o == e) continue;
    const auto& v = mesh.element(o);
    if (std::all_of(key.begin(), key.end(), [&](NodeId n) { return std::find(v.begin(), v.end(), n) != v.end(); }))
      return o;
  }
  return -1;
}

/// Claim C3 on one shrink set, phase by phase. Each phase returns the first
/// violation it finds ("" when it finds none), in words after `where()`.
/// This deliberately repeats the selection's work from other data
/// (membership, node sets, SPEC §3's boundary rule written out again)
/// rather than calling the kernel's code: an independent rebuild is what
/// makes the check a check.
template <int D>
struct PairingCheck {
  const Mesh<D>& mesh;
  const UniformRefinementZone<D>& urz;
  const ShrinkSet& s;
  const PairingContext& ctx;
  std::vector<ElementId> pair_elements;  ///< every element of the pair's layers
  std::vector<ElementId> r_elements;     ///< R within the pair (gather_r)
  std::vector<NodeId> r_nodes;           ///< their nodes, sorted, each once

  const SlicePair& pair() const { return s.pair; }
  int axis() const { return s.pair.axis; }
  bool in_s(ElementId e) const { return std::binary_search(s.elements.begin(), s.elements.end(), e); }
  bool in_closure(ElementId e) const { return std::binary_search(s.closure.begin(), s.closure.end(), e); }
  bool in_pair(ElementId e) const { return pair().contains_layer(mesh.layer(e, axis())); }
  bool in_r(ElementId e) const {
    const ElementInfo& i = mesh.info(e);
    return urz.contains(i.cell) || (ctx.rule == RefinementRule::C && i.shrink_pass >= 0 && i.shrink_pass < ctx.pass);
  }
  std::string name(ElementId e) const {
    return "element " + std::to_string(e) + " (in " + cell_name(mesh.grid(), mesh.info(e).cell) + ")";
  }
  std::string where() const {
    const SlicePair& p = pair();
    return "pass X" + std::to_string(ctx.pass + 1) + ", pair of layers " + std::to_string(p.first_layer) +
           (p.layers == 2 ? "-" + std::to_string(p.first_layer + 1) : "") + " on axis " + std::to_string(axis() + 1) +
           ": ";
  }
  /// A facet's other element, from node sets alone (independent of the kernel's Mesh::across).
  ElementId across(ElementId e, int f) const { return other_side(mesh, e, f); }

  std::string aligned_and_sorted() const {
    if (!(pair() == slice_pair_of_layer(axis(), mesh.grid().extent(axis()), ctx.pair_offset, pair().first_layer,
                                        ctx.pair_width)))
      return "is not an aligned slice pair";
    if (!std::is_sorted(s.elements.begin(), s.elements.end()) ||
        std::adjacent_find(s.elements.begin(), s.elements.end()) != s.elements.end())
      return "the shrink set's elements are not distinct and sorted";
    return "";
  }

  std::string within_pair() {
    for (ElementId e : s.elements)
      if (!in_pair(e)) return name(e) + " is in the shrink set but outside the pair";
    // The pair's elements, gathered through its cells (only the pair's layers
    // are visited: the pairs of a pass together visit the grid, or the mesh's
    // window of it, once).
    Index<D> lo = mesh.window().lo, hi = mesh.window().hi;
    lo[axis()] = std::max(lo[axis()], pair().first_layer);
    hi[axis()] = std::min(hi[axis()], pair().first_layer + pair().layers);
    if (lo[axis()] < hi[axis()])
      for_each_index(lo, hi, [&](const Index<D>& i) {
        const auto& in_cell = mesh.elements_of_cell(mesh.grid().cell_id(i));
        pair_elements.insert(pair_elements.end(), in_cell.begin(), in_cell.end());
      });
    std::sort(pair_elements.begin(), pair_elements.end());
    return "";
  }

  /// R's elements within the pair, and their nodes (sorted, each once: R's elements share most of them).
  void gather_r() {
    for (ElementId e : pair_elements)
      if (in_r(e)) {
        r_elements.push_back(e);
        const auto& v = mesh.element(e);
        r_nodes.insert(r_nodes.end(), v.begin(), v.end());
      }
    std::sort(r_nodes.begin(), r_nodes.end());
    r_nodes.erase(std::unique(r_nodes.begin(), r_nodes.end()), r_nodes.end());
  }

  /// R and its node neighbourhood within the pair are in S.
  std::string holds_r_and_its_neighbours() const {
    for (ElementId e : r_elements)
      if (!in_s(e)) return name(e) + " is in R but not in the shrink set";
    for (NodeId n : r_nodes)
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o) && !in_s(o))
          return name(o) + " shares node " + std::to_string(n) + " with R but is not in the shrink set";
    return "";
  }

  /// The congruence closure, recomputed: R and its node neighbourhood
  /// within the pair, closed across faces normal to the axis through
  /// dual-sheet elements; it must equal the shrink set's (element-level
  /// selection), or at least be closed (whole-cell selection).
  std::string congruent() const {
    const int d = axis();
    if (!std::includes(s.elements.begin(), s.elements.end(), s.closure.begin(), s.closure.end()))
      return "the congruence closure is not contained in the shrink set";
    if (ctx.element_level) {
      // Membership over the pair's elements only (every element added is in the pair).
      std::vector<char> member(pair_elements.size(), 0);
      auto slot = [&](ElementId o) {
        return static_cast<std::size_t>(std::lower_bound(pair_elements.begin(), pair_elements.end(), o) -
                                        pair_elements.begin());
      };
      std::vector<ElementId> work;
      auto add = [&](ElementId o) {
        char& in = member[slot(o)];
        if (!in) {
          in = 1;
          work.push_back(o);
        }
      };
      for (ElementId e : r_elements) add(e);
      for (NodeId n : r_nodes)
        for (ElementId o : mesh.elements_of_node(n))
          if (in_pair(o)) add(o);
      std::vector<ElementId> closure = work;
      while (ctx.congruence && !work.empty()) {
        const ElementId e = work.back();
        work.pop_back();
        for (int side = 0; side < 2; ++side) {
          const ElementId o = across(e, Cube<D>::facet(d, side));
          if (o >= 0 && in_pair(o) && (mesh.info(o).sheet_mask >> d & 1) && !member[slot(o)]) {
            add(o);
            closure.push_back(o);
          }
        }
      }
      std::sort(closure.begin(), closure.end());
      if (closure != s.closure) {
        for (ElementId o : closure)
          if (!in_closure(o))
            return "not congruent: " + name(o) + " belongs to the congruence closure of R but not to the shrink set's";
        return "the shrink set's closure holds elements that neither R, their node neighbours nor congruence put there";
      }
    } else if (ctx.congruence) {
      for (ElementId e : s.closure)
        for (int side = 0; side < 2; ++side) {
          const ElementId o = across(e, Cube<D>::facet(d, side));
          if (o >= 0 && in_pair(o) && (mesh.info(o).sheet_mask >> d & 1) && !in_closure(o))
            return "not congruent: " + name(o) + " lies across the axis-" + std::to_string(d + 1) + " face of " +
                   name(e) + " but is not in the shrink set";
        }
    }
    return "";
  }

  /// Repairs add only elements of the pair at the nodes they repaired.
  std::string repairs_local() const {
    for (ElementId e : s.elements) {
      if (in_closure(e)) continue;
      const auto& v = mesh.element(e);
      if (std::none_of(s.repair_nodes.begin(), s.repair_nodes.end(),
                       [&](NodeId n) { return std::find(v.begin(), v.end(), n) != v.end(); }))
        return name(e) + " is in the shrink set, but neither in the closure nor at a repaired node";
    }
    return "";
  }

  /// F rebuilt from membership: facets whose other side is not in S, and
  /// the domain-boundary facets SPEC §3 selects (normal to the axis; a full
  /// pair, or an axis one layer thick and its high face). It must be the
  /// surface that was pillowed.
  std::string surface_rebuilt(std::vector<Facet>& f) const {
    const int extent = mesh.grid().extent(axis());
    for (ElementId e : s.elements)
      for (int k = 0; k < Cube<D>::facets; ++k) {
        const ElementId o = across(e, k);
        if (o >= 0) {
          if (!in_s(o)) f.push_back({e, k});
          continue;
        }
        int plane_axis = -1, side = 0;
        if (!on_one_domain_plane(mesh, mesh.facet_nodes(e, k), 0.0, plane_axis, side))
          return "facet " + std::to_string(k) + " of " + name(e) +
                 " has no neighbour and is not on the domain boundary";
        if (plane_axis == axis() && (pair().layers == ctx.pair_width || (extent == 1 && side == 1)))
          f.push_back({e, k});
      }
    std::sort(f.begin(), f.end());
    if (f != s.surface)
      return "the pillowed surface (" + std::to_string(s.surface.size()) +
             " faces) is not F rebuilt from the shrink set (" + std::to_string(f.size()) + " faces)";
    return "";
  }

  /// Manifold: every ridge of F in exactly two faces of F, or in one on the
  /// domain boundary; the faces of F at each node connected through ridges.
  std::string manifold(const std::vector<Facet>& f) const {
    using Ridge = std::array<NodeId, Cube<D - 1>::corners_per_facet>;
    std::vector<std::pair<Ridge, int>> ridges;    // (sorted ridge, face index into f)
    std::vector<std::pair<NodeId, int>> at_node;  // (node, face index)
    for (int i = 0; i < static_cast<int>(f.size()); ++i) {
      const auto fn = mesh.facet_nodes(f[i].element, f[i].facet);
      for (NodeId n : fn) at_node.push_back({n, i});
      for (int g = 0; g < Cube<D - 1>::facets; ++g) {
        Ridge ridge{};
        for (int j = 0; j < Cube<D - 1>::corners_per_facet; ++j) ridge[j] = fn[Cube<D - 1>::facet_corner(g, j)];
        std::sort(ridge.begin(), ridge.end());
        ridges.push_back({ridge, i});
      }
    }
    std::sort(ridges.begin(), ridges.end());
    std::sort(at_node.begin(), at_node.end());
    UnionFind fans(at_node.size());  // over (node, face) pairs: the faces of F at a node joined through ridges
    auto slot = [&](NodeId n, int face) {
      return static_cast<std::size_t>(std::lower_bound(at_node.begin(), at_node.end(), std::make_pair(n, face)) -
                                      at_node.begin());
    };
    for (std::size_t i = 0; i < ridges.size();) {
      std::size_t j = i;
      while (j < ridges.size() && ridges[j].first == ridges[i].first) ++j;
      int plane_axis = -1, side = 0;
      if (!(j - i == 2 || (j - i == 1 && on_one_domain_plane(mesh, ridges[i].first, 0.0, plane_axis, side))))
        return "F is not a manifold: a ridge at node " + std::to_string(ridges[i].first.front()) + " lies in " +
               std::to_string(j - i) + " faces of F";
      if (j - i == 2)
        for (NodeId n : ridges[i].first) fans.unite(slot(n, ridges[i].second), slot(n, ridges[i + 1].second));
      i = j;
    }
    for (std::size_t i = 0; i < at_node.size();) {
      std::size_t j = i;
      while (j < at_node.size() && at_node[j].first == at_node[i].first) ++j;
      for (std::size_t k = i + 1; k < j; ++k)
        if (fans.find(k) != fans.find(i))
          return "F is not a manifold: its faces at node " + std::to_string(at_node[i].first) +
                 " form more than one fan";
      i = j;
    }
    return "";
  }

  /// Saddles (the kernel's definition, surface_defects(), on the rebuilt F:
  /// the one part not rebuilt independently) may remain only where the
  /// repair was exhausted: every element of the pair within two rings of the
  /// node is in S, and the repair reported it.
  std::string saddles_reported(const std::vector<Facet>& f) const {
    const SurfaceDefects defects = surface_defects(mesh, f, true);
    if (static_cast<int>(defects.saddle.size()) > s.residual_saddles)
      return "F has a saddle at node " + std::to_string(defects.saddle.front()) +
             " that the repair neither removed nor reported";
    for (NodeId n : defects.saddle)
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o))
          for (NodeId m : mesh.element(o))
            for (ElementId q : mesh.elements_of_node(m))
              if (in_pair(q) && !in_s(q))
                return "F has a saddle at node " + std::to_string(n) + " although " + name(q) +
                       ", two rings away, could still have been added";
    return "";
  }
};

}  // namespace detail

template <int D>
void pairing_rule(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const ShrinkSet& s,
                  const PairingContext& ctx, Report& r) {
  r.claim = Claim::PairingRule;
  detail::PairingCheck<D> c{mesh, urz, s, ctx, {}, {}, {}};
  std::vector<Facet> f;
  std::string failure = c.aligned_and_sorted();
  if (failure.empty()) failure = c.within_pair();
  if (failure.empty()) c.gather_r();
  if (failure.empty()) failure = c.holds_r_and_its_neighbours();
  if (failure.empty()) failure = c.congruent();
  if (failure.empty()) failure = c.repairs_local();
  if (failure.empty()) failure = c.surface_rebuilt(f);
  if (failure.empty()) failure = c.manifold(f);
  if (failure.empty() && ctx.saddle_free) failure = c.saddles_reported(f);
  if (!failure.empty()) r.fail(c.where() + failure);
}

}  // namespace pillow::check
