#pragma once
/// @file surface_cones.hpp
/// Per node of F: the inward corner normals of the faces of F around it and
/// the axes along which its duplicate may move (all but the normals of domain
/// planes that the node lies on and no face of F at it covers: there the
/// duplicate slides within the boundary, SPEC §3).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "../numerics/direction_cone.hpp"
#include "domain_boundary.hpp"
#include "facet_normals.hpp"
#include "mesh.hpp"

namespace pillow {

template <int D>
struct SurfaceCones {
  std::vector<NodeId> nodes;                   ///< nodes of F, increasing
  std::vector<std::vector<Point<D>>> normals;  ///< inward corner normals per node
  std::vector<unsigned> free_axes;             ///< bit a set: the duplicate may move along a
  std::vector<std::vector<int>> faces;         ///< indices into F of the faces at each node

  int slot(NodeId n) const {
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), n);
    return it != nodes.end() && *it == n ? static_cast<int>(it - nodes.begin()) : -1;
  }
};

template <int D>
SurfaceCones<D> surface_cones(const Mesh<D>& mesh, const std::vector<Facet>& surface);

extern template SurfaceCones<2> surface_cones<2>(const Mesh<2>& mesh, const std::vector<Facet>& surface);
extern template SurfaceCones<3> surface_cones<3>(const Mesh<3>& mesh, const std::vector<Facet>& surface);

}  // namespace pillow
