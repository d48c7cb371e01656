/// @file check3.cpp
/// The checks compiled for D = 3: the claims of the register and the checks of meshes we did not make.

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

template Report all_cubes<3>(const Mesh<3>& mesh);
template Report conformal<3>(const Mesh<3>& mesh);
template Report same_mesh<3>(const Mesh<3>& a, const Mesh<3>& b);
template Report element_counts<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz);
template Report geometry_preserved<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);
template CellLocality cell_locality<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);
template Report positively_oriented<3>(const StructuredGrid<3>& grid);
template Report positive_jacobians<3>(const Mesh<3>& mesh);
template void pairing_rule<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz, const ShrinkSet& s,
                              const PairingContext& ctx, Report& r);
template Report smoothing_preserved<3>(const std::vector<Point<3>>& before, const Mesh<3>& mesh);
template CornerPoints<3> parametric_corners<3>(const Mesh<3>& mesh, ElementId e);
template bool centroid_in_cell<3>(const CornerPoints<3>& u, const Index<3>& cell);
template std::vector<Report> check_result<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz,
                                             Report pairing, const Report& pillows);
template CheckedRefinement<3> refine_and_check<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                  const UniformRefinementZone<3>&, const RefinementOptions&,
                                                  const RefinementObserver<3>&, bool, Materialise,
                                                  const BeforeWindow<3>&);

template MeshCheckReport check_refinement<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz, bool every_axis,
                                             int refinement);
template MeshCheckReport check_refined_arrays<3>(const std::vector<Point<3>>&,
                                                  const std::vector<std::array<NodeId, Cube<3>::corners>>&,
                                                  const StructuredGrid<3>*, const UniformRefinementZone<3>*, int);
template CubeMesh<3> cube_mesh<3>(const io::ReadMesh& m);
template double median_edge_length<3>(const CubeMesh<3>& m);
template std::pair<Eigen::Matrix<double, 2, 1>, double> nearest_on_facet<3>(const FacetPoints<3>& f, const Point<3>& p);
template double bucket_size<3>(const std::vector<Point<3>>& lo, const std::vector<Point<3>>& hi);
template class BoxBuckets<3>;
template MeshTopology<3> check_conformity<3>(const CubeMesh<3>& m, double tol, MeshCheckReport& r);
template void check_inverted<3>(const CubeMesh<3>& m, const MeshTopology<3>& t, MeshCheckReport& r);
template std::vector<std::int64_t> check_against_domain<3>(const CubeMesh<3>& m, const MeshTopology<3>& t, const OriginalDomain<3>& o,
                                      double tol, double volume_tol, int expect, MeshCheckReport& r);
template OriginalDomain<3> original_from_grid<3>(const StructuredGrid<3>& grid, const UniformRefinementZone<3>* zone);
template OriginalDomain<3> original_from_mesh<3>(const CubeMesh<3>& mesh, std::vector<char> selected, double tol,
                                                 const std::string& file);
template CheckedMesh<3> checked_mesh<3>(const io::ReadMesh& read, const std::string& file,
                                        const std::optional<OriginalDomain<3>>& domain, const MeshCheckOptions& opt);
template CheckedMesh<3> checked_cube_mesh<3>(CubeMesh<3> mesh, MeshCheckReport header, bool single_precision_points,
                                             const std::optional<OriginalDomain<3>>& domain,
                                             const MeshCheckOptions& opt);
template std::vector<std::uint64_t> cell_patterns<3>(const CubeMesh<3>& m, const MeshTopology<3>& t,
                                                     const OriginalDomain<3>& o,
                                                     const std::vector<std::int64_t>& cell_of);
template DiffReport diff_refinements<3>(const io::ReadMesh& theirs, const std::string& their_file,
                                        const io::ReadMesh& reference, const std::string& reference_file,
                                        const OriginalDomain<3>& domain, const MeshCheckOptions& opt,
                                        CellAssignment by);
template MeshCheckReport check_mesh<3>(const io::ReadMesh& read, const std::string& file,
                                       const std::optional<OriginalDomain<3>>& domain, const MeshCheckOptions& opt);

template Report nested_element_counts<3>(const LeveledMesh<3>&, const std::vector<const UniformRefinementZone<3>*>&,
                                         const std::vector<const std::vector<char>*>&);

}  // namespace pillow::check
