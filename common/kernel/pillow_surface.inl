#pragma once
/// @file pillow_surface.inl
/// Bodies of pillow_surface.hpp: F, and its manifold and saddle conditions.

#include <algorithm>
#include <array>
#include <stdexcept>

#include "../numerics/direction_cone.hpp"
#include "../numerics/union_find.hpp"
#include "pillow_surface.hpp"

namespace pillow {

namespace detail {
constexpr int ridge_size(int D) { return D >= 2 ? 1 << (D - 2) : 1; }

template <int D>
using Ridge = std::array<NodeId, ridge_size(D)>;

/// The 2(D-1) ridges (facets of the facet) of facet f of e, nodes sorted.
template <int D>
std::vector<Ridge<D>> ridges_of(const Mesh<D>& mesh, const Facet& face) {
  const auto fn = mesh.facet_nodes(face.element, face.facet);
  std::vector<Ridge<D>> out;
  for (int j = 0; j < D - 1; ++j)
    for (int s = 0; s < 2; ++s) {
      Ridge<D> r{};
      int m = 0;
      for (int k = 0; k < Cube<D>::corners_per_facet; ++k)
        if (((k >> j) & 1) == s) r[m++] = fn[k];
      std::sort(r.begin(), r.end());
      out.push_back(r);
    }
  return out;
}

}  // namespace detail

template <int D>
std::vector<Facet> pillow_surface(const Mesh<D>& mesh, const std::vector<ElementId>& s, const Marks& in_s,
                                  const SlicePair& pair) {
  std::vector<Facet> out;
  for (ElementId e : s)
    for (int f = 0; f < Cube<D>::facets; ++f) {
      const auto nb = mesh.across(e, f);
      if (nb) {
        if (!in_s.contains(nb->element)) out.push_back({e, f});
      } else {
        const BoundaryPlane plane = boundary_plane_of_facet(mesh, e, f);
        if (plane.axis < 0 && mesh.on_window_side(e, f))
          throw WindowTooSmall("a shrink set reaches a side of the window inside the grid");
        if (plane.axis < 0)
          throw std::logic_error("a facet without a neighbour is not on the domain boundary (non-conformal mesh)");
        if (pillow_boundary_face(pair, mesh.grid().extent(pair.axis), plane)) out.push_back({e, f});
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

template <int D>
SurfaceDefects surface_defects(const Mesh<D>& mesh, const std::vector<Facet>& faces, bool check_saddles) {
  using R = detail::Ridge<D>;
  SurfaceDefects out;
  // Ridges with the faces that hold them.
  std::vector<std::pair<R, int>> ridges;
  for (int i = 0; i < static_cast<int>(faces.size()); ++i)
    for (const R& r : detail::ridges_of(mesh, faces[i])) ridges.push_back({r, i});
  std::sort(ridges.begin(), ridges.end());

  auto on_common_plane = [&](const R& r) {
    for (int b = 0; b < D; ++b)
      for (int s = 0; s < 2; ++s) {
        bool all = true;
        for (NodeId n : r) all = all && mesh.grid().on_boundary(mesh.param(n), b, s);
        if (all) return true;
      }
    return false;
  };

  // Per node: the faces of F around it, joined through ridges of F.
  std::vector<std::pair<NodeId, int>> node_faces;
  for (int i = 0; i < static_cast<int>(faces.size()); ++i)
    for (NodeId n : mesh.facet_nodes(faces[i].element, faces[i].facet)) node_faces.push_back({n, i});
  std::sort(node_faces.begin(), node_faces.end());

  std::vector<NodeId> bad;
  for (std::size_t i = 0; i < ridges.size();) {
    std::size_t j = i;
    while (j < ridges.size() && ridges[j].first == ridges[i].first) ++j;
    const std::size_t count = j - i;
    const bool ok = count == 2 || (count == 1 && on_common_plane(ridges[i].first));
    if (!ok) bad.insert(bad.end(), ridges[i].first.begin(), ridges[i].first.end());
    i = j;
  }
  // Fan condition (D = 3): the faces around a node must be one component of
  // the graph whose edges are ridges of F through that node.
  if constexpr (D >= 3) {
    for (std::size_t i = 0; i < node_faces.size();) {
      std::size_t j = i;
      while (j < node_faces.size() && node_faces[j].first == node_faces[i].first) ++j;
      const NodeId n = node_faces[i].first;
      UnionFind local(j - i);
      std::vector<std::pair<R, int>> rs;
      for (std::size_t k = i; k < j; ++k)
        for (const R& r : detail::ridges_of(mesh, faces[node_faces[k].second]))
          if (std::find(r.begin(), r.end(), n) != r.end()) rs.push_back({r, static_cast<int>(k - i)});
      std::sort(rs.begin(), rs.end());
      for (std::size_t a = 0; a + 1 < rs.size(); ++a)
        if (rs[a].first == rs[a + 1].first)
          local.unite(static_cast<std::size_t>(rs[a].second), static_cast<std::size_t>(rs[a + 1].second));
      if (local.sets() != 1) bad.push_back(n);
      i = j;
    }
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  out.manifold = bad;

  if (check_saddles) {
    for (std::size_t i = 0; i < node_faces.size();) {
      std::size_t j = i;
      int signs[D] = {};
      while (j < node_faces.size() && node_faces[j].first == node_faces[i].first) {
        const Facet& fc = faces[node_faces[j].second];
        const int a = Cube<D>::facet_axis(fc.facet);
        signs[a] |= Cube<D>::facet_side(fc.facet) == 0 ? 1 : 2;  // inward +a : inward -a
        ++j;
      }
      for (int a = 0; a < D; ++a)
        if (signs[a] == 3) {
          out.saddle.push_back(node_faces[i].first);
          break;
        }
      i = j;
    }
    // Geometric saddles: on faces tilted by earlier pillows the labels can
    // hide an empty (or nearly empty) cone of valid directions.
    const SurfaceCones<D> cones = surface_cones(mesh, faces);
    for (std::size_t i = 0; i < cones.nodes.size(); ++i)
      if (cone_margin_below<D>(cones.normals[i], cones.free_axes[i], kMinConeMargin))
        out.saddle.push_back(cones.nodes[i]);
    std::sort(out.saddle.begin(), out.saddle.end());
    out.saddle.erase(std::unique(out.saddle.begin(), out.saddle.end()), out.saddle.end());
  }
  return out;
}

}  // namespace pillow
