#pragma once
/// @file jacobian.hpp
/// Claim C5 (thesis §1.1.2, Fig. 1-1; SPEC §4): every corner of every element
/// has a positive Jacobian determinant, and so does every hex's centre
/// (Verdict's principal axes, as VTK and Cubit measure it; issue 14). What
/// placement guarantees, and why: proofs/jacobian.md.

#include <string>

#include "../kernel/mesh.hpp"
#include "../quality/element_quality.hpp"
#include "../quality/metrics.hpp"
#include "report.hpp"

namespace pillow::check {

/// @return the first element and corner (or centre) whose determinant is not
///         positive (not-a-number counts as not positive).
template <int D>
Report positive_jacobians(const Mesh<D>& mesh);

extern template Report positive_jacobians<2>(const Mesh<2>& mesh);
extern template Report positive_jacobians<3>(const Mesh<3>& mesh);

}  // namespace pillow::check
