#pragma once
/// @file shrink_set.inl
/// Body of select_shrink_set() (shrink_set.hpp), in its named phases:
/// R, the node neighbourhood of R in the pair (or the whole-cell footprint),
/// the congruence closure, and the manifold and saddle repair.

#include <algorithm>
#include <stdexcept>
#include <string>

#include "../numerics/index_box.hpp"
#include "shrink_set.hpp"

namespace pillow {

namespace detail {

/// One selection: the pair, the rule, and S growing in `marks`.
template <int D>
struct ShrinkSetBuilder {
  const Mesh<D>& mesh;
  const UniformRefinementZone<D>& urz;
  const SlicePair& pair;
  int pass;
  RefinementRule rule;
  Marks& marks;

  bool in_pair(ElementId e) const { return pair.contains_layer(mesh.layer(e, pair.axis)); }

  /// Rule B: descends from an Ω_URZ cell; rule C also: was in, or was made by, an earlier pass's shrink set.
  bool in_r(ElementId e) const {
    const ElementInfo& i = mesh.info(e);
    if (urz.contains(i.cell)) return true;
    return rule == RefinementRule::C && i.shrink_pass >= 0 && i.shrink_pass < pass;
  }

  /// R: the elements of the candidate cells that the rule selects.
  std::vector<ElementId> refinement_elements(const std::vector<std::int64_t>& candidate_cells) const {
    std::vector<ElementId> r;
    for (std::int64_t c : candidate_cells)
      for (ElementId e : mesh.elements_of_cell(c))
        if (in_r(e)) r.push_back(e);
    return r;
  }

  /// SPEC §1: R and every element of the pair sharing a node with R.
  void add_node_neighbourhood(const std::vector<ElementId>& r) {
    for (ElementId e : r) {
      marks.insert(e);
      for (NodeId n : mesh.element(e))
        for (ElementId o : mesh.elements_of_node(n))
          if (in_pair(o)) marks.insert(o);
    }
  }

  /// SPEC §2's option: the footprint of R's cells projected along the pass
  /// axis, dilated by one cell, the same in both layers; whole cells.
  void add_whole_cell_footprint(const std::vector<ElementId>& r) {
    const auto& grid = mesh.grid();
    const int d = pair.axis;
    std::vector<std::int64_t> cells;
    for (ElementId e : r) {
      const Index<D> c = grid.cell_index(mesh.info(e).cell);
      Index<D> lo = c, hi = c;  // half-open
      for (int a = 0; a < D; ++a) {
        if (a == d) {
          lo[a] = pair.first_layer;
          hi[a] = pair.first_layer + pair.layers;
        } else {
          lo[a] = std::max(0, c[a] - 1);
          hi[a] = std::min(grid.extent(a), c[a] + 2);
        }
      }
      for_each_index(lo, hi, [&](const Index<D>& k) { cells.push_back(grid.cell_id(k)); });
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    for (std::int64_t c : cells)
      for (ElementId e : mesh.elements_of_cell(c)) marks.insert(e);
  }

  /// Congruence (INTERPRETATIONS I1): close S across faces normal to the
  /// pass axis inside the pair, through elements crossed by the layers'
  /// original dual sheets only.
  void close_congruent() {
    const int d = pair.axis;
    std::vector<ElementId> work = marks.members();
    while (!work.empty()) {
      const ElementId e = work.back();
      work.pop_back();
      for (int side = 0; side < 2; ++side) {
        const auto nb = mesh.across(e, Cube<D>::facet(d, side));
        if (!nb || !in_pair(nb->element)) continue;
        if (!(mesh.info(nb->element).sheet_mask >> d & 1)) continue;
        if (marks.insert(nb->element)) work.push_back(nb->element);
      }
    }
  }

  /// Add the pair's elements at `nodes` to S, recording the repair.
  void grow(const std::vector<NodeId>& nodes, Repair::Kind kind, ShrinkSet& out) {
    if (nodes.empty()) return;
    Repair rep{kind, pass, pair.first_layer, static_cast<int>(nodes.size()), 0};
    out.repair_nodes.insert(out.repair_nodes.end(), nodes.begin(), nodes.end());
    for (NodeId n : nodes)
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o) && marks.insert(o)) ++rep.elements_added;
    out.repairs.push_back(rep);
  }

  /// The nodes of the pair's elements at `nodes`: the next ring around them.
  std::vector<NodeId> ring_around(const std::vector<NodeId>& nodes) const {
    std::vector<NodeId> ring;
    for (NodeId n : nodes)
      for (ElementId o : mesh.elements_of_node(n))
        if (in_pair(o)) ring.insert(ring.end(), mesh.element(o).begin(), mesh.element(o).end());
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    return ring;
  }

  /// SPEC §1's repair: grow S at the nodes where F is not a manifold or has
  /// a saddle, until F has neither (or, at a saddle no growth within the
  /// pair removes, INTERPRETATIONS I14, count it as residual).
  void repair(ShrinkSet& out, bool saddle_repair) {
    while (true) {
      out.elements = marks.sorted();
      out.surface = pillow_surface(mesh, out.elements, marks, pair);
      const SurfaceDefects defects = surface_defects(mesh, out.surface, saddle_repair);
      if (defects.empty()) return;
      const std::size_t before = marks.size();
      grow(defects.manifold, Repair::Kind::Manifold, out);
      grow(defects.saddle, Repair::Kind::Saddle, out);
      if (marks.size() != before) continue;
      // Every element of the pair at the defective nodes is in S already. A
      // non-manifold F cannot be left (proofs/conformality.md shows S = the
      // whole pair is defect-free, so this means a broken invariant). At a
      // saddle (faces tilted by duplicates that had to leave a grid plane),
      // widen S by the next ring of the pair's elements; if that adds
      // nothing either, the saddle is left, counted, and placement does what
      // it can.
      if (!defects.manifold.empty())
        throw std::logic_error(
            "shrink set of pass X" + std::to_string(pass + 1) + ", layer " + std::to_string(pair.first_layer) +
            ": the manifold repair cannot grow S any further (node " + std::to_string(defects.manifold.front()) + ")");
      grow(ring_around(defects.saddle), Repair::Kind::Saddle, out);
      if (marks.size() == before) {
        out.residual_saddles = static_cast<int>(defects.saddle.size());
        return;
      }
    }
  }
};

}  // namespace detail

template <int D>
ShrinkSet select_shrink_set(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const SlicePair& pair,
                            const std::vector<std::int64_t>& candidate_cells, int pass, RefinementRule rule,
                            const ShrinkSetOptions& opt, Marks& marks) {
  detail::ShrinkSetBuilder<D> select{mesh, urz, pair, pass, rule, marks};
  ShrinkSet out;
  out.pair = pair;
  const std::vector<ElementId> r = select.refinement_elements(candidate_cells);
  if (opt.selection == ShrinkSetSelection::Element)
    select.add_node_neighbourhood(r);
  else
    select.add_whole_cell_footprint(r);
  if (opt.congruence) select.close_congruent();
  out.closure = marks.sorted();
  select.repair(out, opt.saddle_repair);
  if (!opt.saddle_repair)
    out.residual_saddles = static_cast<int>(surface_defects(mesh, out.surface, true).saddle.size());
  return out;
}

}  // namespace pillow
