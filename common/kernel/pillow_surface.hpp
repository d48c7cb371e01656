#pragma once
/// @file pillow_surface.hpp
/// F, the surface a shrink set is pillowed along (thesis §2.1; SPEC §1
/// "Pillowing S"), the domain-boundary rule that decides which of S's
/// boundary-lying faces belong to it (SPEC §3), and the manifold and saddle
/// conditions F must meet before it is pillowed (SPEC §1).

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "../numerics/direction_cone.hpp"
#include "domain_boundary.hpp"
#include "element_marks.hpp"
#include "mesh.hpp"
#include "slice_pair.hpp"
#include "surface_cones.hpp"

namespace pillow {

/// F: the faces of S whose other side is not in S, plus the domain-boundary
/// faces that pillow_boundary_face() selects.
/// @param in_s  membership of S.
/// @return faces in increasing (element, facet) order.
template <int D>
std::vector<Facet> pillow_surface(const Mesh<D>& mesh, const std::vector<ElementId>& s, const Marks& in_s, const SlicePair& pair) {
  std::vector<Facet> out;
  for (ElementId e : s)
    for (int f = 0; f < Cube<D>::facets; ++f) {
      const auto nb = mesh.across(e, f);
      if (nb) {
        if (!in_s.contains(nb->element)) out.push_back({e, f});
      } else {
        const BoundaryPlane plane = boundary_plane_of_facet(mesh, e, f);
        if (plane.axis < 0) throw std::logic_error("a facet without a neighbour is not on the domain boundary (non-conformal mesh)");
        if (pillow_boundary_face(pair, mesh.grid().extent(pair.axis), plane)) out.push_back({e, f});
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

/// Smallest cosine between a duplicate's best direction and the nearest face
/// plane of F that counts as a valid cone; below it the node is repaired as
/// a saddle (proofs/jacobian.md).
inline constexpr double kMinConeMargin = 0.05;

/// Nodes where F violates the manifold or the saddle condition.
struct SurfaceDefects {
  std::vector<NodeId> manifold;  ///< nodes of non-manifold ridges, and nodes whose faces of F do not form one fan
  std::vector<NodeId> saddle;    ///< nodes where some axis has inward normals of both signs
  bool empty() const { return manifold.empty() && saddle.empty(); }
};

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

inline int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace detail

/// Check F for the manifold condition (every ridge of F in exactly two faces
/// of F, or one or two on the domain boundary; the faces of F around each node
/// connected through ridges into one fan) and, optionally, the saddle
/// condition (SPEC §1).
/// @param check_saddles  false switches the saddle repair off (--saddle-repair off).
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
      std::vector<int> local(j - i);
      std::iota(local.begin(), local.end(), 0);
      std::vector<std::pair<R, int>> rs;
      for (std::size_t k = i; k < j; ++k)
        for (const R& r : detail::ridges_of(mesh, faces[node_faces[k].second]))
          if (std::find(r.begin(), r.end(), n) != r.end()) rs.push_back({r, static_cast<int>(k - i)});
      std::sort(rs.begin(), rs.end());
      for (std::size_t a = 0; a + 1 < rs.size(); ++a)
        if (rs[a].first == rs[a + 1].first) {
          const int x = detail::find_root(local, rs[a].second), y = detail::find_root(local, rs[a + 1].second);
          local[x] = y;
        }
      int comps = 0;
      for (int k = 0; k < static_cast<int>(local.size()); ++k) comps += detail::find_root(local, k) == k;
      if (comps != 1) bad.push_back(n);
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
      if (cone_centre<D>(cones.normals[i], cones.free_axes[i]).margin < kMinConeMargin) out.saddle.push_back(cones.nodes[i]);
    std::sort(out.saddle.begin(), out.saddle.end());
    out.saddle.erase(std::unique(out.saddle.begin(), out.saddle.end()), out.saddle.end());
  }
  return out;
}

}  // namespace pillow
