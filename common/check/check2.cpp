/// @file check2.cpp
/// The checks compiled for D = 2: the claims of the register and the checks of meshes we did not make.

#include "claims.inl"
#include "conformity.inl"
#include "determinism.inl"
#include "element_counts.inl"
#include "external/cell_pattern.inl"
#include "external/check_refinement.inl"
#include "nested_counts.inl"
#include "external/cube_mesh.inl"
#include "external/domain_checks.inl"
#include "external/geometric_conformity.inl"
#include "external/mesh_check.inl"
#include "external/original_domain.inl"
#include "external/point_location.inl"
#include "external/refinement_diff.inl"
#include "geometry.inl"
#include "input_grid.inl"
#include "jacobian.inl"
#include "pairing_rule.inl"
#include "parametric.inl"
#include "smoothing.inl"

namespace pillow::check {

template Report all_cubes<2>(const Mesh<2>& mesh);
template Report conformal<2>(const Mesh<2>& mesh);
template Report same_mesh<2>(const Mesh<2>& a, const Mesh<2>& b);
template Report element_counts<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz);
template Report geometry_preserved<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
template CellLocality cell_locality<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
template Report positively_oriented<2>(const StructuredGrid<2>& grid);
template Report positive_jacobians<2>(const Mesh<2>& mesh);
template void pairing_rule<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, const ShrinkSet& s,
                              const PairingContext& ctx, Report& r);
template Report smoothing_preserved<2>(const std::vector<Point<2>>& before, const Mesh<2>& mesh);
template CornerPoints<2> parametric_corners<2>(const Mesh<2>& mesh, ElementId e);
template bool centroid_in_cell<2>(const CornerPoints<2>& u, const Index<2>& cell);
template std::vector<Report> check_result<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz,
                                             Report pairing, const Report& pillows);
template CheckedRefinement<2> refine_and_check<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                  const UniformRefinementZone<2>&, const RefinementOptions&,
                                                  const RefinementObserver<2>&, bool, Materialise,
                                                  const BeforeWindow<2>&);

template MeshCheckReport check_refinement<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, bool every_axis,
                                             int refinement);
template MeshCheckReport check_refined_arrays<2>(const std::vector<Point<2>>&,
                                                  const std::vector<std::array<NodeId, Cube<2>::corners>>&,
                                                  const StructuredGrid<2>*, const UniformRefinementZone<2>*, int);
template CubeMesh<2> cube_mesh<2>(const io::ReadMesh& m);
template double median_edge_length<2>(const CubeMesh<2>& m);
template std::pair<Eigen::Matrix<double, 1, 1>, double> nearest_on_facet<2>(const FacetPoints<2>& f, const Point<2>& p);
template double bucket_size<2>(const std::vector<Point<2>>& lo, const std::vector<Point<2>>& hi);
template class BoxBuckets<2>;
template MeshTopology<2> check_conformity<2>(const CubeMesh<2>& m, double tol, MeshCheckReport& r);
template void check_inverted<2>(const CubeMesh<2>& m, const MeshTopology<2>& t, MeshCheckReport& r);
template std::vector<std::int64_t> check_against_domain<2>(const CubeMesh<2>& m, const MeshTopology<2>& t, const OriginalDomain<2>& o,
                                      double tol, double volume_tol, int expect, MeshCheckReport& r);
template OriginalDomain<2> original_from_grid<2>(const StructuredGrid<2>& grid, const UniformRefinementZone<2>* zone);
template OriginalDomain<2> original_from_mesh<2>(const CubeMesh<2>& mesh, std::vector<char> selected, double tol,
                                                 const std::string& file);
template CheckedMesh<2> checked_mesh<2>(const io::ReadMesh& read, const std::string& file,
                                        const std::optional<OriginalDomain<2>>& domain, const MeshCheckOptions& opt);
template CheckedMesh<2> checked_cube_mesh<2>(CubeMesh<2> mesh, MeshCheckReport header, bool single_precision_points,
                                             const std::optional<OriginalDomain<2>>& domain,
                                             const MeshCheckOptions& opt);
template std::vector<std::uint64_t> cell_patterns<2>(const CubeMesh<2>& m, const MeshTopology<2>& t,
                                                     const OriginalDomain<2>& o,
                                                     const std::vector<std::int64_t>& cell_of);
template DiffReport diff_refinements<2>(const io::ReadMesh& theirs, const std::string& their_file,
                                        const io::ReadMesh& reference, const std::string& reference_file,
                                        const OriginalDomain<2>& domain, const MeshCheckOptions& opt,
                                        CellAssignment by);
template MeshCheckReport check_mesh<2>(const io::ReadMesh& read, const std::string& file,
                                       const std::optional<OriginalDomain<2>>& domain, const MeshCheckOptions& opt);

template Report nested_element_counts<2>(const LeveledMesh<2>&, const std::vector<const UniformRefinementZone<2>*>&,
                                         const std::vector<const std::vector<char>*>&);

}  // namespace pillow::check
