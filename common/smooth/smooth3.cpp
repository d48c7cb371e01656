/// @file smooth3.cpp
/// The smoothing layer compiled for D = 3.

#include "laplace.inl"
#include "node_star.inl"
#include "optimize.inl"
#include "smooth.inl"
#include "smoothing_problem.inl"
#include "untangle.inl"
#include "worst_patch.inl"

namespace pillow {

template struct SmoothingProblem<3>;
template bool flat_side<3>(const StructuredGrid<3>& grid, int a, int side);
template bool planar_side<3>(const StructuredGrid<3>& grid, int a, int side);
template bool slides_on_side<3>(const Mesh<3>& mesh, NodeId n, int a, int side);
template SmoothingProblem<3> smoothing_problem<3>(const Mesh<3>& mesh, SmoothScope scope,
                                                    const std::vector<char>* fixed);
template struct NodeStar<3>;
template int laplace_smooth<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);
template int optimize_smooth<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);
template int optimize_worst_patches<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);
template int untangle<3>(SmoothingProblem<3>& p, const SmoothOptions& opt);
template SmoothReport smooth<3>(Mesh<3>& mesh, const SmoothOptions& opt);

}  // namespace pillow
