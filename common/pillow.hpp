#pragma once
/// @file pillow.hpp
/// Pillowing a shrink set (thesis §2.1, Fig. 2-1; SPEC §1 "Pillowing S"):
/// each node of F gets exactly one duplicate, the elements of S take the
/// duplicates, and each face of F becomes one new element joining the face's
/// original nodes to their duplicates, descending from the original cell of
/// the shrink-set element it was carved from.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "element_marks.hpp"
#include "mesh.hpp"
#include "node_placement.hpp"
#include "shrink_set.hpp"

namespace pillow {

/// What one pillow did.
struct PillowResult {
  std::vector<ElementId> new_elements;  ///< one per face of F, in F's order
  int duplicated_nodes = 0;
  int invalid_elements = 0;  ///< elements left with a non-positive corner after placement
};

/// Pillow S along its surface F.
/// @param pass  0-based pass index (recorded as created_pass = pass + 1).
/// @pre  s.surface is the manifold, saddle-free pillow surface of s.elements.
/// @post element_count grows by |F|; every node of F has one duplicate used
///       by all elements of S; all other elements are unchanged.
template <int D>
PillowResult pillow(Mesh<D>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement) {
  PillowResult out;
  const auto& grid = mesh.grid();

  // Nodes of F, the inward signs of F's faces around each, and F's boundary planes.
  struct NodeData {
    NodeId node;
    int sign[D];          // inward sign per axis: +1, -1 or 0
    bool covers_plane[D][2];  // some face of F at this node lies on that domain plane
  };
  std::vector<NodeId> nodes;
  for (const Facet& f : s.surface)
    for (NodeId n : mesh.facet_nodes(f.element, f.facet)) nodes.push_back(n);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  auto slot = [&](NodeId n) { return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin()); };

  std::vector<NodeData> data(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    data[i].node = nodes[i];
    for (int a = 0; a < D; ++a) data[i].sign[a] = 0, data[i].covers_plane[a][0] = data[i].covers_plane[a][1] = false;
  }
  for (const Facet& f : s.surface) {
    const int a = Cube<D>::facet_axis(f.facet);
    const int inward = Cube<D>::facet_side(f.facet) == 0 ? 1 : -1;
    const BoundaryPlane plane = mesh.across(f.element, f.facet) ? BoundaryPlane{} : boundary_plane_of_facet(mesh, f.element, f.facet);
    for (NodeId n : mesh.facet_nodes(f.element, f.facet)) {
      NodeData& nd = data[slot(n)];
      nd.sign[a] = inward;  // saddle-free: one sign per axis (a saddle keeps the last)
      if (plane.axis >= 0) nd.covers_plane[plane.axis][plane.side] = true;
    }
  }

  // Structured step: delta_a = shortest inward a-extent of S's edges at n.
  std::vector<Duplicate<D>> dups(nodes.size());
  std::vector<double> delta(nodes.size() * D, std::numeric_limits<double>::infinity());
  for (ElementId e : s.elements) {
    const auto& v = mesh.element(e);
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const auto it = std::lower_bound(nodes.begin(), nodes.end(), v[c]);
      if (it == nodes.end() || *it != v[c]) continue;
      const int i = static_cast<int>(it - nodes.begin());
      for (int a = 0; a < D; ++a) {
        const int dir = Cube<D>::coordinate(c, a) ? -1 : 1;  // the a-edge leaves c toward dir
        if (data[i].sign[a] != dir) continue;
        const double len = std::abs(mesh.param(v[Cube<D>::neighbour(c, a)])[a] - mesh.param(v[c])[a]);
        delta[i * D + a] = std::min(delta[i * D + a], len);
      }
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Point<D> step = Point<D>::Zero();
    const Point<D>& p = mesh.param(nodes[i]);
    for (int a = 0; a < D; ++a) {
      if (data[i].sign[a] == 0 || !std::isfinite(delta[i * D + a])) continue;
      step[a] = data[i].sign[a] * delta[i * D + a];
    }
    // Stay on every domain plane that F does not cover at this node.
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(p, a, side) && !data[i].covers_plane[a][side]) step[a] = 0;
    dups[i].original = nodes[i];
    dups[i].step = step;
    dups[i].rho = placement.rho;
  }

  // Record F's original facet nodes before S takes the duplicates.
  std::vector<typename Mesh<D>::FacetNodes> original_faces;
  original_faces.reserve(s.surface.size());
  for (const Facet& f : s.surface) original_faces.push_back(mesh.facet_nodes(f.element, f.facet));

  for (auto& dp : dups) dp.copy = mesh.add_node(mesh.param(dp.original));
  out.duplicated_nodes = static_cast<int>(dups.size());

  for (ElementId e : s.elements) {
    const auto v = mesh.element(e);
    for (NodeId n : v) {
      const auto it = std::lower_bound(nodes.begin(), nodes.end(), n);
      if (it != nodes.end() && *it == n) mesh.replace_node(e, n, dups[it - nodes.begin()].copy);
    }
    if (mesh.info(e).shrink_pass < 0) mesh.info(e).shrink_pass = static_cast<std::int8_t>(pass);
  }

  for (std::size_t k = 0; k < s.surface.size(); ++k) {
    const Facet& f = s.surface[k];
    const int a = Cube<D>::facet_axis(f.facet), side = Cube<D>::facet_side(f.facet);
    typename Mesh<D>::Corners corners{};
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const int on_face = (c & ~(1 << a)) | (side << a);
      const NodeId orig = original_faces[k][Cube<D>::position_in_facet(f.facet, on_face)];
      corners[c] = Cube<D>::coordinate(c, a) == side ? orig : dups[slot(orig)].copy;
    }
    ElementInfo info = mesh.info(f.element);
    info.created_pass = static_cast<std::int8_t>(pass + 1);
    info.sheet_mask = static_cast<std::uint8_t>(info.sheet_mask & ~(1u << a));
    info.shrink_pass = static_cast<std::int8_t>(pass);
    out.new_elements.push_back(mesh.add_element(corners, info));
  }

  Marks affected;
  for (const auto& dp : dups)
    for (ElementId e : mesh.elements_of_node(dp.copy)) affected.insert(e);
  out.invalid_elements = place_duplicates(mesh, dups, affected.sorted(), placement);
  return out;
}

}  // namespace pillow
