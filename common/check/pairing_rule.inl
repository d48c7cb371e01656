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
    if (std::all_of(key.begin(), key.end(), [&](NodeId n) { return std::find(v.begin(), v.end(), n) != v.end(); })) return o;
  }
  return -1;
}
}  // namespace detail

template <int D>
void pairing_rule(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const ShrinkSet& s, const PairingContext& ctx, Report& r) {
  r.claim = Claim::PairingRule;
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
  // The pair's elements, gathered through its cells (not a scan of the whole mesh).
  std::vector<ElementId> pair_elements;
  for (std::int64_t c = 0; c < mesh.grid().cell_count(); ++c)
    if (p.contains_layer(mesh.grid().cell_index(c)[d]))
      pair_elements.insert(pair_elements.end(), mesh.elements_of_cell(c).begin(), mesh.elements_of_cell(c).end());

  // R and its node neighbourhood within the pair.
  auto in_r = [&](ElementId e) {
    const ElementInfo& i = mesh.info(e);
    return urz.contains(i.cell) || (ctx.rule == RefinementRule::C && i.shrink_pass >= 0 && i.shrink_pass < ctx.pass);
  };
  for (ElementId e : pair_elements) {
    if (!in_r(e)) continue;
    if (!in_s(e)) return r.fail(where + name(e) + " is in R but not in the shrink set");
    for (NodeId n : mesh.element(e))
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o) && !in_s(o)) return r.fail(where + name(o) + " shares node " + std::to_string(n) + " with R but is not in the shrink set");
  }

  // The congruence closure, recomputed: R and its node neighbourhood within
  // the pair, closed across faces normal to d through dual-sheet elements.
  auto in_closure = [&](ElementId e) { return std::binary_search(s.closure.begin(), s.closure.end(), e); };
  if (!std::includes(s.elements.begin(), s.elements.end(), s.closure.begin(), s.closure.end()))
    return r.fail(where + "the congruence closure is not contained in the shrink set");
  if (ctx.element_level) {
    std::vector<char> member(static_cast<std::size_t>(mesh.element_count()), 0);
    std::vector<ElementId> work;
    auto add = [&](ElementId o) {
      if (!member[static_cast<std::size_t>(o)]) {
        member[static_cast<std::size_t>(o)] = 1;
        work.push_back(o);
      }
    };
    for (ElementId e : pair_elements)
      if (in_r(e)) {
        add(e);
        for (NodeId n : mesh.element(e))
          for (ElementId o : mesh.elements_of_node(n))
            if (in_pair(o)) add(o);
      }
    std::vector<ElementId> closure = work;
    while (ctx.congruence && !work.empty()) {
      const ElementId e = work.back();
      work.pop_back();
      for (int side = 0; side < 2; ++side) {
        const ElementId o = detail::other_side(mesh, e, Cube<D>::facet(d, side));
        if (o >= 0 && in_pair(o) && (mesh.info(o).sheet_mask >> d & 1) && !member[static_cast<std::size_t>(o)]) {
          add(o);
          closure.push_back(o);
        }
      }
    }
    std::sort(closure.begin(), closure.end());
    if (closure != s.closure) {
      for (ElementId o : closure)
        if (!in_closure(o)) return r.fail(where + "not congruent: " + name(o) + " belongs to the congruence closure of R but not to the shrink set's");
      return r.fail(where + "the shrink set's closure holds elements that neither R, their node neighbours nor congruence put there");
    }
  } else if (ctx.congruence) {
    for (ElementId e : s.closure)
      for (int side = 0; side < 2; ++side) {
        const ElementId o = detail::other_side(mesh, e, Cube<D>::facet(d, side));
        if (o >= 0 && in_pair(o) && (mesh.info(o).sheet_mask >> d & 1) && !in_closure(o))
          return r.fail(where + "not congruent: " + name(o) + " lies across the axis-" + std::to_string(d + 1) + " face of " + name(e) + " but is not in the shrink set");
      }
  }
  // Repairs add only elements of the pair at the nodes they repaired.
  for (ElementId e : s.elements) {
    if (in_closure(e)) continue;
    const auto& v = mesh.element(e);
    if (std::none_of(s.repair_nodes.begin(), s.repair_nodes.end(), [&](NodeId n) { return std::find(v.begin(), v.end(), n) != v.end(); }))
      return r.fail(where + name(e) + " is in the shrink set, but neither in the closure nor at a repaired node");
  }

  // F rebuilt from membership: facets whose other side is not in S, and the
  // domain-boundary facets SPEC §3 selects (normal to d; a full pair, or an
  // axis one layer thick and its high face).
  std::vector<Facet> f;
  for (ElementId e : s.elements)
    for (int k = 0; k < Cube<D>::facets; ++k) {
      const ElementId o = detail::other_side(mesh, e, k);
      if (o >= 0) {
        if (!in_s(o)) f.push_back({e, k});
        continue;
      }
      int axis = -1, side = 0;
      if (!on_one_domain_plane(mesh, mesh.facet_nodes(e, k), 0.0, axis, side))
        return r.fail(where + "facet " + std::to_string(k) + " of " + name(e) + " has no neighbour and is not on the domain boundary");
      if (axis == d && (p.layers == 2 || (extent == 1 && side == 1))) f.push_back({e, k});
    }
  std::sort(f.begin(), f.end());
  if (f != s.surface)
    return r.fail(where + "the pillowed surface (" + std::to_string(s.surface.size()) + " faces) is not F rebuilt from the shrink set (" + std::to_string(f.size()) + " faces)");

  // Manifold: every ridge of F in exactly two faces of F, or in one on the
  // domain boundary; the faces of F at each node connected through ridges.
  using Ridge = std::array<NodeId, Cube<D - 1>::corners_per_facet>;
  std::vector<std::pair<Ridge, int>> ridges;  // (sorted ridge, face index into f)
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
  auto slot = [&](NodeId n, int face) { return static_cast<std::size_t>(std::lower_bound(at_node.begin(), at_node.end(), std::make_pair(n, face)) - at_node.begin()); };
  for (std::size_t i = 0; i < ridges.size();) {
    std::size_t j = i;
    while (j < ridges.size() && ridges[j].first == ridges[i].first) ++j;
    int axis = -1, side = 0;
    if (!(j - i == 2 || (j - i == 1 && on_one_domain_plane(mesh, ridges[i].first, 0.0, axis, side))))
      return r.fail(where + "F is not a manifold: a ridge at node " + std::to_string(ridges[i].first.front()) + " lies in " + std::to_string(j - i) + " faces of F");
    if (j - i == 2)
      for (NodeId n : ridges[i].first) fans.unite(slot(n, ridges[i].second), slot(n, ridges[i + 1].second));
    i = j;
  }
  for (std::size_t i = 0; i < at_node.size();) {
    std::size_t j = i;
    while (j < at_node.size() && at_node[j].first == at_node[i].first) ++j;
    for (std::size_t k = i + 1; k < j; ++k)
      if (fans.find(k) != fans.find(i))
        return r.fail(where + "F is not a manifold: its faces at node " + std::to_string(at_node[i].first) + " form more than one fan");
    i = j;
  }

  if (!ctx.saddle_free) return;
  // Saddles (the kernel's definition, on the rebuilt F) may remain only where
  // the repair was exhausted: every element of the pair within two rings of
  // the node is in S, and the repair reported it.
  const SurfaceDefects defects = surface_defects(mesh, f, true);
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
