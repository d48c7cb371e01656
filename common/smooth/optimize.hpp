#pragma once
/// @file optimize.hpp
/// Optimisation-based smoothing (`--smooth optimize`): node by node, a few
/// damped Newton steps on a local objective of the corners that move with the
/// node (node_star.hpp), on its analytic gradient (smoothing_term_gradient,
/// NodeStar::gradient; local_minimizer.hpp's minimize_locally_by_gradient:
/// the Hessian by differences of the gradient, then its BFGS update, each
/// node's kept from one sweep to the next, KeptHessian):
///  - MinScaledJacobian: sum of (1/q)^16 over those corners, q the scaled
///    corner Jacobian: a smooth stand-in for maximising their minimum;
///  - InverseMeanRatio: sum of 1/mean ratio (Knupp 2000) over them;
///  - Condition: sum of the corner condition numbers |A| |A^-1| / D (Knupp
///    2000), the objective of the Cubit smoother the thesis's Table 4-1 used.
/// In 3D the hexes' centres (Verdict's principal axes) count in the sum
/// beside the corners, with the same term, and must stay positive.
/// A move is acceptable only when every corner stays positive, no edge at the
/// node shrinks below its floor (SmoothingProblem::edge_floor), and the node's
/// local minimum scaled Jacobian stays at least min(its old value, the mesh
/// minimum at the start of the sweep); unacceptable positions are +inf to the
/// minimiser, so no accepted move inverts an element or lowers the mesh
/// minimum. Boundary nodes move only along the axes smoothing_problem.hpp
/// leaves them. When the sweeps stop, the patch step (worst_patch.hpp) moves
/// the nodes around the worst elements together, under the same rules.
/// Work only where it can change something, with the output of a plain
/// sweep: a node left alone as good enough is not looked at again until a
/// node of its elements moves (settled_nodes.hpp); a trial position is
/// refused by the edge and centroid rules before any Jacobian is computed;
/// the node's fixed corners (NodeStar::fixed_floor) are measured only where
/// the node could be good enough, since no corner falls below the sweep's
/// starting minimum during a sweep and the bound is then that minimum or the
/// moving corners' own.

#include <cmath>
#include <limits>
#include <vector>

#include "../numerics/local_minimizer.hpp"
#include "../quality/metrics.hpp"
#include "node_star.hpp"
#include "smooth_options.hpp"

namespace pillow {

/// Nodes whose local minimum is at least this are left alone.
inline constexpr double kOptimizeEnough = 0.98;
/// Sweeps over which the minimum must rise by the tolerance to go on.
inline constexpr std::size_t kOptimizePatience = 3;
/// The low tail whose mean also counts as progress: the worst 1 % of the elements.
inline constexpr double kOptimizeTail = 0.01;

/// One corner's (or hex centre's) term of the objective: A its Jacobian matrix, q = scaled_determinant(A) > 0.
template <int D>
double smoothing_term(SmoothObjective objective, const Eigen::Matrix<double, D, D>& a, double q) {
  if (objective == SmoothObjective::MinScaledJacobian) {
    const double r = 1 / q, r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    return r8 * r8;
  }
  return objective == SmoothObjective::InverseMeanRatio ? 1 / corner_mean_ratio<D>(a) : corner_condition<D>(a);
}

/// The gradient of smoothing_term(objective, A, scaled_determinant(A)) with respect to A's entries:
///  - MinScaledJacobian, q^-16: -16 q^-17 dq/dA (scaled_determinant_and_gradient);
///  - InverseMeanRatio, T = |A|^2 / (D det^(2/D)): T (2 A / |A|^2 - (2/D) cof(A) / det A);
///  - Condition, |A| |B| / D with B = A^-1: (|B| A / |A| - |A| B^T B B^T / |B|) / D (d B = -B dA B).
/// @param dt  set to the gradient where the term is defined.
/// @return false where it is not (q <= 0: a non-positive determinant or a zero-length column).
template <int D>
bool smoothing_term_gradient(SmoothObjective objective, const Eigen::Matrix<double, D, D>& a,
                             Eigen::Matrix<double, D, D>& dt) {
  if (objective == SmoothObjective::MinScaledJacobian) {
    const double q = scaled_determinant_and_gradient<D>(a, dt);
    if (!(q > 0)) return false;
    const double r = 1 / q, r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    dt *= -16 * r8 * r8 * r;
    return true;
  }
  const double det = a.determinant(), frob2 = a.squaredNorm();
  if (!(det > 0) || !(frob2 > 0)) return false;
  if (objective == SmoothObjective::InverseMeanRatio) {
    const double t = frob2 / (D * std::pow(det, 2.0 / D));
    dt = t * (2 / frob2 * a - (2.0 / D / det) * determinant_gradient<D>(a));
    return true;
  }
  const Eigen::Matrix<double, D, D> b = a.inverse();
  const double na = std::sqrt(frob2), nb = b.norm();
  dt = (nb / na * a - na / nb * (b.transpose() * b * b.transpose())) / D;
  return true;
}

/// Node by node, then around the worst elements (worst_patch.hpp).
/// @return sweeps done.
template <int D>
int optimize_smooth(SmoothingProblem<D>& p, const SmoothOptions& opt);

extern template int optimize_smooth<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
extern template int optimize_smooth<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);

}  // namespace pillow
