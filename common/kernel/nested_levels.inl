#pragma once
/// @file nested_levels.inl
/// Bodies of nested_levels.hpp (instantiated in kernel2.cpp, kernel3.cpp).

#include <stdexcept>
#include <string>

#include "nested_levels.hpp"

namespace pillow {

namespace nested_detail {

template <int D>
std::string cell_name(const Index<D>& c) {
  std::string s = "(";
  for (int d = 0; d < D; ++d) s += (d ? "," : "") + std::to_string(c[d]);
  return s + ")";
}

template <int D>
Index<D> doubled(const Index<D>& n) {
  Index<D> f;
  for (int d = 0; d < D; ++d) f[d] = 2 * n[d];
  return f;
}

}  // namespace nested_detail

template <int D>
LevelGrid<D> level_grid(const Mesh<D>& mesh, const UniformRefinementZone<D>& urz) {
  const StructuredGrid<D>& coarse = mesh.grid();
  const Index<D> fine_ext = nested_detail::doubled<D>(coarse.extents());
  StructuredGrid<D> shape(fine_ext);  // numbering only
  // Every node at the coarse map first; the zone's closure then takes the level's own positions.
  std::vector<Point<D>> coarse_map(static_cast<std::size_t>(shape.node_count()));
  for (std::int64_t k = 0; k < shape.node_count(); ++k) {
    Point<D> p = shape.node_index_to_param(k);
    for (int d = 0; d < D; ++d) p[d] /= 2;
    coarse_map[static_cast<std::size_t>(k)] = coarse.map(p);
  }
  std::vector<Point<D>> nodes = coarse_map;
  LevelGrid<D> out;
  out.coarse_node.assign(nodes.size(), -1);
  for (std::int64_t c : urz.cells()) {
    const Index<D> ci = coarse.cell_index(c);
    const std::vector<ElementId>& elems = mesh.elements_of_cell(c);
    if (static_cast<int>(elems.size()) != Cube<D>::corners)
      throw std::logic_error("level_grid: Ω_URZ cell " + nested_detail::cell_name<D>(ci) + " holds " +
                             std::to_string(elems.size()) + " elements, not " + std::to_string(Cube<D>::corners));
    unsigned seen = 0;
    for (ElementId e : elems) {
      const auto& v = mesh.element(e);
      Point<D> centre = Point<D>::Zero();
      for (NodeId n : v)
        for (int d = 0; d < D; ++d) centre[d] += mesh.param(n)[d] / Cube<D>::corners;
      int s = 0;
      for (int d = 0; d < D; ++d) s |= (centre[d] > ci[d] + 0.5 ? 1 : 0) << d;
      seen |= 1u << s;
      for (int k = 0; k < Cube<D>::corners; ++k) {
        Index<D> f = nested_detail::doubled<D>(ci);
        for (int d = 0; d < D; ++d) f[d] += Cube<D>::coordinate(s, d) + Cube<D>::coordinate(k, d);
        const std::size_t id = static_cast<std::size_t>(shape.node_id(f));
        if (out.coarse_node[id] == -1) {
          out.coarse_node[id] = v[k];
          nodes[id] = mesh.x(v[k]);
        } else if (out.coarse_node[id] != v[k]) {
          throw std::logic_error("level_grid: the elements of Ω_URZ cell " + nested_detail::cell_name<D>(ci) +
                                 " are not a 2^D block of the grid's axes");
        }
      }
    }
    if (seen != (1u << Cube<D>::corners) - 1)
      throw std::logic_error("level_grid: two elements of Ω_URZ cell " + nested_detail::cell_name<D>(ci) +
                             " lie in one half of it");
  }
  // Placeholder nodes (outside the zone's closure) next to it follow its
  // nodes: ring 1 by the mean displacement (from the coarse map) of its zone
  // neighbours, ring 2 by half the mean of its ring-1 neighbours', so that a
  // placeholder cell at a concave corner of the zone, with every corner but
  // one on the zone, stays positive. On the domain's boundary they stay: the
  // domain is the coarse grid's.
  std::vector<int> ring(nodes.size(), 0);  // 0: on the zone's closure, or not yet reached
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (out.coarse_node[k] != -1) ring[k] = -1;
  Index<D> node_ext;
  for (int d = 0; d < D; ++d) node_ext[d] = fine_ext[d] + 1;
  for (int r = 1; r <= 2; ++r) {
    std::vector<std::pair<std::size_t, Point<D>>> moves;
    for (std::int64_t k = 0; k < shape.node_count(); ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      if (ring[kk] != 0) continue;
      const Index<D> n = multi_index(node_ext, k);
      bool boundary = false;
      Index<D> lo, hi;
      for (int d = 0; d < D; ++d) {
        boundary = boundary || n[d] == 0 || n[d] == fine_ext[d];
        lo[d] = std::max(0, n[d] - 1);
        hi[d] = std::min(fine_ext[d] + 1, n[d] + 2);
      }
      if (boundary) continue;
      Point<D> sum = Point<D>::Zero();
      int count = 0;
      for_each_index(lo, hi, [&](const Index<D>& m) {
        const std::size_t j = static_cast<std::size_t>(linear_index(node_ext, m));
        if (ring[j] == (r == 1 ? -1 : 1)) {
          sum += nodes[j] - coarse_map[j];
          ++count;
        }
      });
      if (count) moves.emplace_back(kk, coarse_map[kk] + sum / (r == 1 ? count : 2 * count));
    }
    for (const auto& [k, x] : moves) {
      nodes[k] = x;
      ring[k] = r;
    }
  }
  out.grid = std::make_shared<const StructuredGrid<D>>(fine_ext, std::move(nodes));
  return out;
}

template <int D>
UniformRefinementZone<D> children(const UniformRefinementZone<D>& urz) {
  UniformRefinementZone<D> fine(nested_detail::doubled<D>(urz.extents()));
  for (std::int64_t c : urz.cells()) {
    const Index<D> lo = nested_detail::doubled<D>(urz.index(c));
    Index<D> hi = lo;
    for (int d = 0; d < D; ++d) hi[d] += 2;
    fine.set_box(lo, hi, true);
  }
  return fine;
}

template <int D>
std::optional<Index<D>> nesting_violation(const UniformRefinementZone<D>& coarse, const UniformRefinementZone<D>& fine,
                                          int margin) {
  if (fine.extents() != nested_detail::doubled<D>(coarse.extents()))
    throw std::invalid_argument("nesting_violation: the fine region's grid is not twice the coarse one");
  for (std::int64_t f : fine.cells())
    if (!nests<D>(coarse, fine.index(f), margin)) return fine.index(f);
  return std::nullopt;
}

template <int D>
bool nests(const UniformRefinementZone<D>& coarse, const Index<D>& c, int margin) {
  Index<D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = std::max(0, c[d] - margin);
    hi[d] = std::min(2 * coarse.extents()[d], c[d] + margin + 1);
  }
  bool ok = true;
  for_each_index(lo, hi, [&](const Index<D>& n) {
    Index<D> parent;
    for (int d = 0; d < D; ++d) parent[d] = n[d] / 2;
    ok = ok && coarse.contains(parent);
  });
  return ok;
}

template <int D>
LeveledMesh<D> compose_levels(const std::vector<LevelInput<D>>& levels) {
  LeveledMesh<D> out;
  if (levels.empty()) return out;
  // Level k's element e is kept unless level k+1 refines inside its cell.
  // node_of[k][n]: the output node of level k's node n (-1: not yet made).
  std::vector<std::vector<NodeId>> node_of(levels.size());
  const int L = static_cast<int>(levels.size());
  // Original cell (level 1's grid) of a cell of level k's grid.
  auto original_of = [&](int k, std::int64_t cell) {
    Index<D> c = levels[k].mesh->grid().cell_index(cell);
    for (int d = 0; d < D; ++d) c[d] >>= k;
    return levels[0].mesh->grid().cell_id(c);
  };
  auto output_node = [&](int k, NodeId n) -> NodeId {
    NodeId& slot = node_of[k][static_cast<std::size_t>(n)];
    if (slot != -1) return slot;
    const Mesh<D>& mesh = *levels[k].mesh;
    if (k > 0 && mesh.is_original_node(n)) {
      const NodeId coarse = (*levels[k].coarse_node)[static_cast<std::size_t>(n)];
      if (coarse != -1) {
        // A node of the coarser zone's boundary: it must not have moved.
        const Mesh<D>& up = *levels[k - 1].mesh;
        if (mesh.x(n) != up.x(coarse))
          throw std::logic_error("compose_levels: level " + std::to_string(k + 1) + " moved node " + std::to_string(n) +
                                 " on level " + std::to_string(k) + "'s Ω_URZ");
        NodeId& up_slot = node_of[k - 1][static_cast<std::size_t>(coarse)];
        if (up_slot == -1) {
          up_slot = static_cast<NodeId>(out.points.size());
          out.points.push_back(up.x(coarse));
        }
        return slot = up_slot;
      }
    }
    slot = static_cast<NodeId>(out.points.size());
    out.points.push_back(mesh.x(n));
    return slot;
  };
  for (int k = 0; k < L; ++k) node_of[k].assign(static_cast<std::size_t>(levels[k].mesh->node_count()), -1);
  for (int k = 0; k < L; ++k) {
    const Mesh<D>& mesh = *levels[k].mesh;
    const UniformRefinementZone<D>& urz = *levels[k].urz;
    const UniformRefinementZone<D>* next = k + 1 < L ? levels[k + 1].urz : nullptr;
    for (ElementId e = 0; e < mesh.element_count(); ++e) {
      const ElementInfo& info = mesh.info(e);
      const Index<D> ci = mesh.grid().cell_index(info.cell);
      const bool touched = touched_cell<D>(mesh, *levels[k].ever_in_shrink_set, info.cell);
      if (k > 0) {
        Index<D> parent;
        for (int d = 0; d < D; ++d) parent[d] = ci[d] / 2;
        if (!levels[k - 1].urz->contains(parent)) {
          if (touched)
            throw std::logic_error("compose_levels: level " + std::to_string(k + 1) + " refined cell " +
                                   nested_detail::cell_name<D>(ci) + ", outside level " + std::to_string(k) +
                                   "'s Ω_URZ");
          continue;  // a placeholder cell of the fine grid; level k's elements cover it
        }
      }
      if (next && urz.contains(info.cell)) continue;  // level k+1 refines it again
      std::array<NodeId, Cube<D>::corners> v;
      for (int c = 0; c < Cube<D>::corners; ++c) v[c] = output_node(k, mesh.element(e)[c]);
      out.elements.push_back(v);
      out.level.push_back(touched ? k + 1 : k);
      out.original_cell.push_back(original_of(k, info.cell));
      out.created_pass.push_back(info.created_pass);
      if (touched || k == 0) {
        out.level_cell.push_back(info.cell);
      } else {  // an untouched cell of level k+1's grid: a uniform element of level k
        Index<D> parent;
        for (int d = 0; d < D; ++d) parent[d] = ci[d] / 2;
        out.level_cell.push_back(levels[k - 1].mesh->grid().cell_id(parent));
      }
    }
  }
  // Nodes only the replaced elements used are left out.
  std::vector<NodeId> renumber(out.points.size(), -1);
  std::vector<Point<D>> points;
  for (auto& v : out.elements)
    for (NodeId& n : v) {
      NodeId& r = renumber[static_cast<std::size_t>(n)];
      if (r == -1) {
        r = static_cast<NodeId>(points.size());
        points.push_back(out.points[static_cast<std::size_t>(n)]);
      }
      n = r;
    }
  out.points = std::move(points);
  return out;
}

}  // namespace pillow
