#pragma once
/// @file direction_cone.hpp
/// The cone of valid directions of a duplicate node (SPEC §1 "Saddle
/// condition"): the directions v with v . N_f > 0 for the inward corner
/// normal N_f of every face of F at the node. Its best direction (the one
/// maximising the smallest v . N_f over unit v) is w / |w| for the point w of
/// the normals' convex hull closest to the origin, and the cone is empty
/// exactly when that point is the origin (Gordan's alternative). The
/// minimum-norm point is found by Frank–Wolfe iterations with exact line
/// search, which stop when w . N_f >= |w|^2 - tol for all f (its optimality
/// condition).

#include <vector>

#include "point.hpp"

namespace pillow {

template <int D>
struct ConeCentre {
  Point<D> direction = Point<D>::Zero();  ///< unit, or zero when the cone is empty
  double margin = -1;                     ///< min_f direction . N_f (cosine to the nearest face plane)
};

/// @param normals    unit inward normals, at least one.
/// @param free_axes  bit a clear: the direction must have a zero a-component
///                   (a duplicate held on a domain plane); the normals are
///                   projected onto the free subspace first.
template <int D>
ConeCentre<D> cone_centre(const std::vector<Point<D>>& normals, unsigned free_axes = (1u << D) - 1);

/// cone_centre(normals, free_axes).margin < threshold, the same answer for every input, found sooner where the
/// cone is empty or narrow: the iterations stop once an iterate of the hull's nearest point is shorter than the
/// threshold (the best margin is at most its length, and cone_centre's margin at most the best).
/// @param threshold  positive (a threshold at or below zero runs every iteration).
template <int D>
bool cone_margin_below(const std::vector<Point<D>>& normals, unsigned free_axes, double threshold);

extern template ConeCentre<2> cone_centre<2>(const std::vector<Point<2>>&, unsigned);
extern template ConeCentre<3> cone_centre<3>(const std::vector<Point<3>>&, unsigned);
extern template bool cone_margin_below<2>(const std::vector<Point<2>>&, unsigned, double);
extern template bool cone_margin_below<3>(const std::vector<Point<3>>&, unsigned, double);

}  // namespace pillow
