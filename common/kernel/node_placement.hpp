#pragma once
/// @file node_placement.hpp
/// Where the duplicate of each node of F goes (SPEC §3 "Node placement"; the
/// thesis left geometry to Cubit). Argument and limits: proofs/jacobian.md.
///
/// Work is in parametric (index) space, where original cell c is [c, c+1]^D:
///  1. Structured step (structured_steps). The faces of F at node n are
///     grouped by label (axis a, inward side); each group g adds
///     delta_g * u_g (u_g its mean inward unit normal, delta_g the shortest
///     extent along u_g of the shrink-set elements lying inward of n along a).
///     The duplicate goes to n + rho * step, rho = 1/2: on an undistorted grid
///     this halves every Ω_URZ element exactly. A step closer than
///     kStepConeMargin to a face plane of F is replaced by the best direction
///     of the cone of valid directions (direction_cone.hpp); components
///     normal to a domain plane that F does not cover at n are zero.
///  2. Validity (place_duplicates). Every element around a duplicate is
///     checked at all 2^D corners in physical space, and a hex at its centre
///     too (Verdict's principal axes, claim C5: a trilinear map can fold
///     inside with every corner positive); where a scaled Jacobian there is
///     below kMinScaledCorner, rho of its duplicates is halved
///     (a small enough step inside the cone is valid, proofs/jacobian.md),
///     at most max_halvings (6) times: a step 2^-7 of its length is a collapse
///     in the making (claim C1), and a direction wrong in physical or
///     parametric space stays wrong at any length.
///  2b. Untangling: the duplicates of elements still below the margin
///     descend sum (kUntangleTarget - q)^2 over their moving corners, a
///     finite objective that an invalid start can descend.
///  3. Local quality search. Duplicate by duplicate, a few damped Newton
///     steps (smooth/local_minimizer.hpp) on a smooth stand-in for the
///     minimum scaled Jacobian of the corners it moves; every accepted move
///     keeps them valid and no moving hex's centre below the margin (or below
///     its start, where it starts lower), and no edge at it shorter than
///     kMinEdgeKept of its shortest. Only this pillow's duplicates move.
///  4. Repair of the low elements. Where an affected element is still below
///     kRepairBelow, its nodes other than the grid's (this pillow's
///     duplicates, and the nodes earlier pillows placed, the original nodes
///     of F among them) take more sweeps of the same search; an earlier node
///     stays on the grid planes it lies on and inside its parametric cell.
///  5. Final repair (repair_low_elements, after the last pass). The elements of
///     the whole mesh still below kRepairBelow take step 4 once more, with
///     every node's lowest moving corner as a floor and no edge at it shorter
///     than its shortest: a pillow's step 4 sees only its own affected
///     elements, and the ones later pillows left alone keep whatever the
///     search paths gave them.
///  6. Patches (place_worst_patches, placement_patch.hpp, after step 5). The
///     created nodes within one ring of the worst element move together,
///     under step 5's rules, then around the next worst: steps 3 to 5 move
///     one node at a time, and stop where lifting the worst corner needs two
///     neighbours to move at once.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../numerics/direction_cone.hpp"
#include "../numerics/local_minimizer.hpp"
#include "element_marks.hpp"
#include "facet_normals.hpp"
#include "mesh.hpp"
#include "pillow_surface.hpp"
#include "placement_options.hpp"
#include "surface_cones.hpp"

namespace pillow {

/// Valid with a margin: every scaled corner Jacobian (and a hex's at its
/// centre) at least kMinScaledCorner, so that no later pass inherits a corner that rounding
/// alone keeps positive.
inline constexpr double kMinScaledCorner = 1e-3;

/// The placement objective's term (1/q)^8 for one corner of quality q
/// (step 3 below): the exponent 8 makes the sum stand in for the minimum.
inline double inverse_power(double q) {
  const double r = 1 / q, r2 = r * r, r4 = r2 * r2;
  return r4 * r4;
}
/// A duplicate whose objective is no larger than if every moving corner had
/// this quality is left where steps 1 and 2 put it (a single corner may be
/// lower, e.g. one at 0.7 among fifteen at 1 in 3D).
inline constexpr double kSearchEnough = 0.9;

/// The quality search keeps each duplicate at least this fraction of its
/// placed distance from its original (scaled Jacobians cannot see a pillow
/// element squashed flat).
inline constexpr double kMinStepKept = 0.5;

/// The searches of steps 3 and 4 keep every edge at a moving node at least
/// this fraction of its shortest edge where they found it (claim C1: scaled
/// Jacobians cannot see two nodes closing on each other).
inline constexpr double kMinEdgeKept = 0.5;

/// Step 4 repairs the elements of a pillow whose lowest scaled corner
/// Jacobian is below this, moving all their nodes but the grid's.
inline constexpr double kRepairBelow = 0.5;

/// Untangling (step 2b) pushes every moving corner's scaled Jacobian toward
/// at least this.
inline constexpr double kUntangleTarget = 0.2;

/// A structured step shorter than this fraction of the shortest extent of
/// its shrink-set elements (zeroed fixed axes left only a sliver) is replaced
/// by the cone's best direction at that extent.
inline constexpr double kMinStepOfExtent = 0.25;

/// A structured step closer than this cosine to a face plane of F is
/// replaced by the cone's best direction.
inline constexpr double kStepConeMargin = 0.45;

/// Step 1: the structured step of every node of F (parametric, at rho = 1).
///
/// The faces of F around node n are grouped by label (axis a, inward side);
/// each group contributes delta_g * u_g, where u_g is the group's mean inward
/// unit normal and delta_g the shortest extent along u_g, seen from n, of the
/// elements of S lying inward of n along a (twice the centroid's offset: the
/// edge length for a box). On an undistorted grid this is the structured
/// sum_a s_a delta_a e_a. If the sum comes within kStepConeMargin of leaving
/// the cone {v : v . N_f > 0 for every face f of F at n} (tilted faces made
/// by earlier pillows), the cone's best direction replaces it. Components normal to a domain plane that no face of F at
/// n lies on are zero: such duplicates slide within the boundary. Where it can, the step keeps the duplicate on the
/// grid planes shared by the cells of its shrink-set elements (`cell_fixed`, cell_fixed_axes()).
/// @param cones       surface_cones(mesh, surface): F's nodes, their corner normals and free axes.
/// @param cell_fixed  per node of cones.nodes: axes the step should not move along.
/// @return one step per node of cones.nodes, same order.
template <int D>
std::vector<Point<D>> structured_steps(const Mesh<D>& mesh, const std::vector<ElementId>& shrink_set,
                                       const std::vector<Facet>& surface, const SurfaceCones<D>& cones,
                                       const std::vector<unsigned>& cell_fixed);

/// Per node of F: bit a set when the elements of S at the node descend from
/// original cells on both sides of the grid plane normal to a through it; a
/// duplicate moving along a would leave one of those cells.
/// @param shrink_set  S, increasing element ids.
template <int D>
std::vector<unsigned> cell_fixed_axes(const Mesh<D>& mesh, const std::vector<ElementId>& shrink_set,
                                      const SurfaceCones<D>& cones);

/// One duplicated node of F.
template <int D>
struct Duplicate {
  NodeId original = -1;
  NodeId copy = -1;
  Point<D> step = Point<D>::Zero();  ///< parametric displacement at rho = 1
  double rho = 0.5;
  unsigned free_axes = (1u << D) - 1;  ///< axes it may move along (surface_cones.hpp)
};

/// Place the duplicates of one pillow.
/// @param dups      the duplicates, with `step` and `rho` set (step 1 above).
/// @param affected  every element holding a duplicate node.
/// @post each duplicate sits at original + rho * step (parametric), moved
///       by the quality search of step 3 and the repair of step 4 where that
///       helped; nodes earlier pillows placed in the affected elements may have
///       moved too (steps 2b and 4, inside their parametric cells; the grid's
///       own nodes never move); returns the number
///       of affected elements left with a scaled corner (or hex centre)
///       Jacobian below kMinScaledCorner (0 unless neither the halvings nor the untangling
///       made them valid).
template <int D>
int place_duplicates(Mesh<D>& mesh, std::vector<Duplicate<D>>& dups, const std::vector<ElementId>& affected,
                     const PlacementOptions& opt);

/// Step 5: the repair of step 4 on every element of the mesh whose lowest
/// scaled corner Jacobian (as placement judges it) is below kRepairBelow and
/// that has a node other than the grid's, with opt.repair_keeps_lowest set.
/// @post neither the mesh's lowest scaled corner Jacobian, nor its lowest
///       with the hex centres, nor its shortest edge is lower than before;
///       no element's lowest corner is lower than before; the grid's nodes
///       have not moved, and every other node is inside its parametric cell
///       and on the grid planes it lay on; returns the number of those
///       elements below kMinScaledCorner.
template <int D>
int repair_low_elements(Mesh<D>& mesh, const PlacementOptions& opt);

extern template std::vector<Point<2>> structured_steps<2>(const Mesh<2>& mesh, const std::vector<ElementId>& shrink_set,
                                                          const std::vector<Facet>& surface,
                                                          const SurfaceCones<2>& cones,
                                                          const std::vector<unsigned>& cell_fixed);
extern template std::vector<Point<3>> structured_steps<3>(const Mesh<3>& mesh, const std::vector<ElementId>& shrink_set,
                                                          const std::vector<Facet>& surface,
                                                          const SurfaceCones<3>& cones,
                                                          const std::vector<unsigned>& cell_fixed);
extern template std::vector<unsigned> cell_fixed_axes<2>(const Mesh<2>& mesh, const std::vector<ElementId>& shrink_set,
                                                         const SurfaceCones<2>& cones);
extern template std::vector<unsigned> cell_fixed_axes<3>(const Mesh<3>& mesh, const std::vector<ElementId>& shrink_set,
                                                         const SurfaceCones<3>& cones);
extern template int place_duplicates<2>(Mesh<2>& mesh, std::vector<Duplicate<2>>& dups,
                                        const std::vector<ElementId>& affected, const PlacementOptions& opt);
extern template int place_duplicates<3>(Mesh<3>& mesh, std::vector<Duplicate<3>>& dups,
                                        const std::vector<ElementId>& affected, const PlacementOptions& opt);
extern template int repair_low_elements<2>(Mesh<2>& mesh, const PlacementOptions& opt);
extern template int repair_low_elements<3>(Mesh<3>& mesh, const PlacementOptions& opt);

}  // namespace pillow
