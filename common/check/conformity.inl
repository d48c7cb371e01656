#pragma once
/// @file conformity.inl
/// Bodies of conformity.hpp: claims C1 and C2.

#include "conformity.hpp"
#include <limits>

#include "../numerics/counting_order.hpp"

namespace pillow::check {

namespace detail {
/// Orientation of facet f of e as a cyclic order: for D = 3 the facet's
/// corners walked as the cycle (0,1,3,2), reversed when the outward normal
/// induces the negative orientation; for D = 2 the edge's two nodes.
template <int D>
std::array<NodeId, Cube<D>::corners_per_facet> oriented_facet(const Mesh<D>& mesh, ElementId e, int f) {
  const auto fn = mesh.facet_nodes(e, f);
  std::array<NodeId, Cube<D>::corners_per_facet> ring{};
  for (int k = 0; k < Cube<D>::corners_per_facet; ++k) ring[k] = fn[gray(k)];
  if (Cube<D>::facet_orientation(f) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

/// The shortest of the 2^(D-1) D edges of an element.
template <int D>
double shortest_edge(const CornerPoints<D>& x) {
  double s = std::numeric_limits<double>::infinity();
  for (int k = 0; k < Cube<D>::corners; ++k)
    for (int d = 0; d < D; ++d)
      if (!Cube<D>::coordinate(k, d)) s = std::min(s, (x[Cube<D>::neighbour(k, d)] - x[k]).norm());
  return s;
}

/// True when two cyclic orders of the same node set run opposite ways.
template <std::size_t N>
bool opposite_cycles(const std::array<NodeId, N>& a, const std::array<NodeId, N>& b) {
  if constexpr (N == 2) return a[0] == b[1] && a[1] == b[0];  // an edge: no cyclic freedom
  for (std::size_t s = 0; s < N; ++s) {
    bool rev = true;
    for (std::size_t k = 0; k < N; ++k) rev = rev && a[k] == b[(s + N - k) % N];
    if (rev) return true;
  }
  return false;
}
}  // namespace detail

template <int D>
Report all_cubes(const Mesh<D>& mesh) {
  Report r;
  r.claim = Claim::AllCubes;
  const StructuredGrid<D>& grid = mesh.grid();
  std::int64_t cell = -1;
  double cell_edge = 0;  // shortest physical edge of `cell`
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    auto v = mesh.element(e);
    std::sort(v.begin(), v.end());
    if (std::adjacent_find(v.begin(), v.end()) != v.end()) {
      r.fail("element " + std::to_string(e) + " repeats a node");
      continue;
    }
    if (mesh.info(e).cell != cell) {
      cell = mesh.info(e).cell;
      cell_edge = detail::shortest_edge<D>(grid_cell_corners(grid, cell));
    }
    const CornerPoints<D> x = corner_points(mesh, e);
    for (int k = 0; k < Cube<D>::corners; ++k)
      for (int d = 0; d < D; ++d) {
        if (Cube<D>::coordinate(k, d)) continue;
        const double l = (x[Cube<D>::neighbour(k, d)] - x[k]).norm();
        if (!(l >= kMinEdgeFraction * cell_edge)) {
          r.fail("element " + std::to_string(e) + " of " + cell_name(grid, cell) + " has an edge of length " +
                 number(l) + ", below 2^-18 of the cell's shortest edge " + number(cell_edge) +
                 " (collapsed: coincident nodes)");
          k = Cube<D>::corners;
          break;
        }
      }
  }
  return r;
}

template <int D>
Report conformal(const Mesh<D>& mesh) {
  Report r;
  r.claim = Claim::Conformal;
  using Key = std::array<NodeId, Cube<D>::corners_per_facet>;
  struct Entry {
    Key key;
    ElementId e;
    int f;
  };
  // Every facet as element * 2D + facet, grouped by its smallest node (a counting sort), then each group sorted by
  // the facet's nodes: the facets in (nodes, element) order, as one sort of them all would give, group by group.
  constexpr int F = Cube<D>::facets;
  auto entry = [&](std::size_t ef) {
    const auto e = static_cast<ElementId>(ef / F);
    const int f = static_cast<int>(ef % F);
    Key k = mesh.facet_nodes(e, f);
    std::sort(k.begin(), k.end());
    return Entry{k, e, f};
  };
  CountingOrder by_node =
      counting_order(static_cast<std::size_t>(mesh.element_count()) * F, static_cast<std::size_t>(mesh.node_count()),
                     [&](std::size_t ef) {
                       const auto fn = mesh.facet_nodes(static_cast<ElementId>(ef / F), static_cast<int>(ef % F));
                       return static_cast<std::size_t>(*std::min_element(fn.begin(), fn.end()));
                     });
  std::vector<Entry> all;
  for (std::size_t n = 0; n < by_node.groups(); ++n) {
    all.clear();
    for (std::size_t ef : by_node.group(n)) all.push_back(entry(ef));
    stable_sort_group(all.begin(), all.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
    for (std::size_t i = 0; i < all.size();) {  // the runs of one key lie in one group
      std::size_t j = i;
      while (j < all.size() && all[j].key == all[i].key) ++j;
      const auto where = [&](std::size_t k) {
        return "element " + std::to_string(all[k].e) + " facet " + std::to_string(all[k].f);
      };
      if (j - i > 2) {
        r.fail(where(i) + " is shared by " + std::to_string(j - i) + " elements");
      } else if (j - i == 1) {
        if (boundary_plane_of_facet(mesh, all[i].e, all[i].f).axis < 0 && !mesh.is_window_face(all[i].e, all[i].f))
          r.fail(where(i) + " has no neighbour and is not on the domain boundary (hanging node or gap)");
      } else {
        const auto a = detail::oriented_facet(mesh, all[i].e, all[i].f);
        const auto b = detail::oriented_facet(mesh, all[i + 1].e, all[i + 1].f);
        if (!detail::opposite_cycles(a, b))
          r.fail(where(i) + " and element " + std::to_string(all[i + 1].e) +
                 " induce the same orientation on their shared facet");
      }
      i = j;
    }
  }
  return r;
}

}  // namespace pillow::check
