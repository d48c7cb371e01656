#pragma once
/// @file untangle.hpp
/// Untangling (run before any smoother when a corner is not positive, e.g. on
/// an inverted input or a graded grid where placement could not keep C5,
/// proofs/jacobian.md): node by node, around the nodes of the elements with
/// a corner below kSmoothUntangleTarget, minimise Knupp's untangling function in a
/// smooth form, sum over the moving corners of max(0, beta - q)^2 with q the
/// scaled corner Jacobian and beta = kSmoothUntangleTarget (Knupp, "Hexahedral and
/// tetrahedral mesh untangling", Eng. Comput. 17 (2001): zero exactly when
/// every corner reaches beta). A move is taken only when it lowers that sum
/// and no positive corner around the node turns non-positive: untangling
/// never inverts a corner that was valid (a valid corner may lose quality on
/// the way; the smoother that follows works on that).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../numerics/local_minimizer.hpp"
#include "node_star.hpp"
#include "smooth_options.hpp"

namespace pillow {

/// Corners below this scaled Jacobian are tangled, for the smoother's untangler (node placement's
/// own untangling aims higher, kUntangleTarget in kernel/node_placement.hpp: it has the grid to stay in).
inline constexpr double kSmoothUntangleTarget = 0.05;

/// @return the number of elements still with a corner that is not positive.
template <int D>
int untangle(SmoothingProblem<D>& p, const SmoothOptions& opt);

extern template int untangle<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
extern template int untangle<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);

}  // namespace pillow
