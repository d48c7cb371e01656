#pragma once
/// @file parametric.hpp
/// Small predicates the checks share, in the grid's parametric (index)
/// space, where original cell c is the box [c, c+1]^D (mesh.hpp).

#include <algorithm>
#include <cmath>

#include "../kernel/mesh.hpp"
#include "../numerics/corner_jacobian.hpp"

namespace pillow::check {

/// Parametric corner points of element e, in the Cube<D> bit order.
template <int D>
CornerPoints<D> parametric_corners(const Mesh<D>& mesh, ElementId e);

/// True when the mean of the corners u lies in the closed box of `cell`.
template <int D>
bool centroid_in_cell(const CornerPoints<D>& u, const Index<D>& cell);

/// True when every node lies on one domain boundary plane (within
/// `tolerance` in index units); that plane's axis and side.
template <int D, typename Nodes>
bool on_one_domain_plane(const Mesh<D>& mesh, const Nodes& nodes, double tolerance, int& axis, int& side) {
  for (axis = 0; axis < D; ++axis)
    for (side = 0; side < 2; ++side) {
      const double want = side ? mesh.grid().extent(axis) : 0.0;
      if (std::all_of(nodes.begin(), nodes.end(),
                      [&](NodeId n) { return std::abs(mesh.param(n)[axis] - want) <= tolerance; }))
        return true;
    }
  return false;
}

extern template CornerPoints<2> parametric_corners<2>(const Mesh<2>& mesh, ElementId e);
extern template CornerPoints<3> parametric_corners<3>(const Mesh<3>& mesh, ElementId e);
extern template bool centroid_in_cell<2>(const CornerPoints<2>& u, const Index<2>& cell);
extern template bool centroid_in_cell<3>(const CornerPoints<3>& u, const Index<3>& cell);

}  // namespace pillow::check
