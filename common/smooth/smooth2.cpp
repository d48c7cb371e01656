/// @file smooth2.cpp
/// The smoothing layer compiled for D = 2.

#include "laplace.inl"
#include "node_star.inl"
#include "optimize.inl"
#include "smooth.inl"
#include "smoothing_problem.inl"
#include "untangle.inl"
#include "worst_patch.inl"

namespace pillow {

template struct SmoothingProblem<2>;
template bool flat_side<2>(const StructuredGrid<2>& grid, int a, int side);
template bool planar_side<2>(const StructuredGrid<2>& grid, int a, int side);
template bool slides_on_side<2>(const Mesh<2>& mesh, NodeId n, int a, int side);
template SmoothingProblem<2> smoothing_problem<2>(const Mesh<2>& mesh, SmoothScope scope,
                                                    const std::vector<char>* fixed);
template struct NodeStar<2>;
template int laplace_smooth<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
template int optimize_smooth<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
template int optimize_worst_patches<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
template int untangle<2>(SmoothingProblem<2>& p, const SmoothOptions& opt);
template SmoothReport smooth<2>(Mesh<2>& mesh, const SmoothOptions& opt);

}  // namespace pillow
