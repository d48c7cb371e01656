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
std::vector<Facet> pillow_surface(const Mesh<D>& mesh, const std::vector<ElementId>& s, const Marks& in_s,
                                  const SlicePair& pair);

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

/// Check F for the manifold condition (every ridge of F in exactly two faces
/// of F, or one or two on the domain boundary; the faces of F around each node
/// connected through ridges into one fan) and, optionally, the saddle
/// condition (SPEC §1).
/// @param check_saddles  false switches the saddle repair off (--saddle-repair off).
template <int D>
SurfaceDefects surface_defects(const Mesh<D>& mesh, const std::vector<Facet>& faces, bool check_saddles);

extern template std::vector<Facet> pillow_surface<2>(const Mesh<2>& mesh, const std::vector<ElementId>& s,
                                                     const Marks& in_s, const SlicePair& pair);
extern template std::vector<Facet> pillow_surface<3>(const Mesh<3>& mesh, const std::vector<ElementId>& s,
                                                     const Marks& in_s, const SlicePair& pair);
extern template SurfaceDefects surface_defects<2>(const Mesh<2>& mesh, const std::vector<Facet>& faces,
                                                  bool check_saddles);
extern template SurfaceDefects surface_defects<3>(const Mesh<3>& mesh, const std::vector<Facet>& faces,
                                                  bool check_saddles);

}  // namespace pillow
