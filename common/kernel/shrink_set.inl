#pragma once
/// @file shrink_set.inl
/// Body of select_shrink_set() (shrink_set.hpp).

#include "shrink_set.hpp"

namespace pillow {

template <int D>
ShrinkSet select_shrink_set(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz, const SlicePair& pair,
                            const std::vector<std::int64_t>& candidate_cells, int pass, RefinementRule rule,
                            const ShrinkSetOptions& opt, Marks& marks) {
  const int d = pair.axis;
  auto in_pair = [&](ElementId e) { return pair.contains_layer(mesh.layer(e, d)); };
  auto in_r = [&](ElementId e) {
    const ElementInfo& i = mesh.info(e);
    if (urz.contains(i.cell)) return true;
    return rule == RefinementRule::C && i.shrink_pass >= 0 && i.shrink_pass < pass;
  };

  std::vector<ElementId> r;
  for (std::int64_t c : candidate_cells)
    for (ElementId e : mesh.elements_of_cell(c))
      if (in_r(e)) r.push_back(e);

  ShrinkSet out;
  out.pair = pair;

  if (opt.selection == ShrinkSetSelection::Element) {
    for (ElementId e : r) {
      marks.insert(e);
      for (NodeId n : mesh.element(e))
        for (ElementId o : mesh.elements_of_node(n))
          if (in_pair(o)) marks.insert(o);
    }
  } else {
    // Footprint of R's cells projected along d, dilated by one cell.
    const auto& grid = mesh.grid();
    std::vector<std::int64_t> cells;
    for (ElementId e : r) {
      Index<D> c = grid.cell_index(mesh.info(e).cell);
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

  // Congruence: close S across faces normal to d inside the pair, through
  // elements crossed by the layers' original dual sheets only.
  auto close_congruent = [&]() {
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
  };
  if (opt.congruence) close_congruent();
  out.closure = marks.sorted();

  // Manifold and saddle repair.
  while (true) {
    out.elements = marks.sorted();
    out.surface = pillow_surface(mesh, out.elements, marks, pair);
    const SurfaceDefects defects = surface_defects(mesh, out.surface, opt.saddle_repair);
    if (defects.empty()) break;
    auto grow = [&](const std::vector<NodeId>& nodes, Repair::Kind kind) {
      if (nodes.empty()) return;
      Repair rep{kind, pass, pair.first_layer, static_cast<int>(nodes.size()), 0};
      out.repair_nodes.insert(out.repair_nodes.end(), nodes.begin(), nodes.end());
      for (NodeId n : nodes)
        for (ElementId o : mesh.elements_of_node(n))
          if (in_pair(o) && marks.insert(o)) ++rep.elements_added;
      out.repairs.push_back(rep);
    };
    const std::size_t before = marks.size();
    grow(defects.manifold, Repair::Kind::Manifold);
    grow(defects.saddle, Repair::Kind::Saddle);
    if (marks.size() == before) {
      // Every element of the pair at the defective nodes is in S already. A
      // non-manifold F cannot be left (proofs/conformality.md shows S = the
      // whole pair is defect-free, so this means a broken invariant). At a
      // saddle (faces tilted by duplicates that had to leave a grid plane),
      // widen S by the next ring of the pair's elements; if that adds
      // nothing either, the saddle is left, counted, and placement does what
      // it can.
      if (!defects.manifold.empty())
        throw std::logic_error("shrink set of pass X" + std::to_string(pass + 1) + ", layer " + std::to_string(pair.first_layer) +
                               ": the manifold repair cannot grow S any further (node " + std::to_string(defects.manifold.front()) + ")");
      std::vector<NodeId> ring;
      for (NodeId n : defects.saddle)
        for (ElementId o : mesh.elements_of_node(n))
          if (in_pair(o)) ring.insert(ring.end(), mesh.element(o).begin(), mesh.element(o).end());
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      grow(ring, Repair::Kind::Saddle);
      if (marks.size() == before) {
        out.residual_saddles = static_cast<int>(defects.saddle.size());
        break;
      }
    }
  }
  if (!opt.saddle_repair) {
    const SurfaceDefects s = surface_defects(mesh, out.surface, true);
    out.residual_saddles = static_cast<int>(s.saddle.size());
  }
  return out;
}

}  // namespace pillow
