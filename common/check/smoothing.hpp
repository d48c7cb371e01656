#pragma once
/// @file smoothing.hpp
/// Claim S1 (issue 4): smoothing kept the mesh valid and the domain exact.
/// Checked against the positions before smoothing, from the node parameters
/// (which smoothing leaves alone) rather than from the smoother's own
/// bookkeeping:
///  - a node on one boundary plane kept its coordinate on that plane's axis;
///    a node on two or more (a boundary edge or corner) did not move at all;
///  - the total physical measure is unchanged (relative 1e-9);
///  - every element whose centroid lay inside its original cell (as the grid
///    places it) still has it there, so the Ω_URZ cells still hold their 2^D
///    elements when counted by centroid (`pillowref check`);
///  - no edge collapsed: every edge is at least kEdgeFloor times the
///    shortest edge its two nodes had before (the scaled Jacobian alone
///    does not notice an edge shrinking to nothing);
///  - no element has more
///    non-positive corners than before, and when every corner was positive
///    before, every corner is positive after and the minimum scaled
///    Jacobian did not go down (on a tangled input the untangler may trade
///    one negative corner for others).

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "../kernel/mesh.hpp"
#include "../numerics/multilinear.hpp"
#include "../quality/element_quality.hpp"
#include "../smooth/smoothing_problem.hpp"
#include "report.hpp"

namespace pillow::check {

/// @param before  physical positions before smoothing, per node of `mesh`.
template <int D>
Report smoothing_preserved(const std::vector<Point<D>>& before, const Mesh<D>& mesh);

extern template Report smoothing_preserved<2>(const std::vector<Point<2>>& before, const Mesh<2>& mesh);
extern template Report smoothing_preserved<3>(const std::vector<Point<3>>& before, const Mesh<3>& mesh);

}  // namespace pillow::check
