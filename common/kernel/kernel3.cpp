/// @file kernel3.cpp
/// The kernel compiled for D = 3: every template of common/kernel/ instantiated once.

#include "domain_boundary.inl"
#include "facet_normals.inl"
#include "memory_estimate.inl"
#include "mesh.inl"
#include "nested_levels.inl"
#include "node_placement.inl"
#include "pillow.inl"
#include "pillow_surface.inl"
#include "placement_patch.inl"
#include "refinement_window.inl"
#include "shrink_set.inl"
#include "structured_grid.inl"
#include "surface_cones.inl"
#include "two_refinement.inl"
#include "uniform_refinement_zone.inl"

namespace pillow {

template class StructuredGrid<3>;
template CornerPoints<3> grid_cell_corners<3>(const StructuredGrid<3>&, std::int64_t);
template struct LinearisedCellDepth<3>;
template double depth_in_grid_cell<3>(const StructuredGrid<3>&, const Point<3>&, std::int64_t);
template class UniformRefinementZone<3>;
template class Mesh<3>;
template BoundaryPlane boundary_plane_of_facet<3>(const Mesh<3>&, ElementId, int);
template Point<3> inward_corner_normal<3>(const Mesh<3>&, ElementId, int, int, const Point<3>&);
template Point<3> inward_facet_normal<3>(const Mesh<3>&, ElementId, int);
template SurfaceCones<3> surface_cones<3>(const Mesh<3>& mesh, const std::vector<Facet>& surface);
template std::vector<Facet> pillow_surface<3>(const Mesh<3>& mesh, const std::vector<ElementId>& s, const Marks& in_s,
                                              const SlicePair& pair);
template SurfaceDefects surface_defects<3>(const Mesh<3>& mesh, const std::vector<Facet>& faces, bool check_saddles);
template ShrinkSet select_shrink_set<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz, const SlicePair& pair,
                                        const std::vector<std::int64_t>& candidate_cells, int pass, RefinementRule rule,
                                        const ShrinkSetOptions& opt, Marks& marks);
template std::vector<Point<3>> structured_steps<3>(const Mesh<3>& mesh, const std::vector<ElementId>& shrink_set,
                                                   const std::vector<Facet>& surface, const SurfaceCones<3>& cones,
                                                   const std::vector<unsigned>& cell_fixed);
template std::vector<unsigned> cell_fixed_axes<3>(const Mesh<3>& mesh, const std::vector<ElementId>& shrink_set,
                                                  const SurfaceCones<3>& cones);
template int place_duplicates<3>(Mesh<3>& mesh, std::vector<Duplicate<3>>& dups, const std::vector<ElementId>& affected,
                                 const PlacementOptions& opt);
template int repair_low_elements<3>(Mesh<3>& mesh, const PlacementOptions& opt);
template int place_worst_patches<3>(Mesh<3>& mesh);
template PillowResult pillow<3>(Mesh<3>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement);
template std::vector<int> pass_axes<3>(const RefinementOptions&);
template RefinementResult<3> two_refine<3>(std::shared_ptr<const StructuredGrid<3>>, const UniformRefinementZone<3>&,
                                           const RefinementOptions&, const RefinementObserver<3>&,
                                           const std::optional<CellWindow<3>>&);
template CellWindow<3> window_around<3>(const UniformRefinementZone<3>&, int);
template std::vector<CellWindow<3>> windows_to_try<3>(const UniformRefinementZone<3>&);
template bool window_held<3>(const RefinementResult<3>&);
template RefinementResult<3> two_refine_on_window<3>(std::shared_ptr<const StructuredGrid<3>>,
                                                     const UniformRefinementZone<3>&, const RefinementOptions&,
                                                     const std::function<RefinementObserver<3>(int)>&,
                                                     const BeforeWindow<3>&);
template ElementId whole_element<3>(const Mesh<3>&, ElementId);
template NodeId whole_node<3>(const Mesh<3>&, NodeId);
template WholeMesh<3> whole_mesh<3>(const Mesh<3>&);
template std::uint64_t window_memory_estimate<3>(const StructuredGrid<3>&, const UniformRefinementZone<3>&,
                                                 const CellWindow<3>&, bool, int);
template std::int64_t halo_cells<3>(const UniformRefinementZone<3>& urz, int radius);
template std::int64_t element_estimate<3>(const StructuredGrid<3>& grid, const UniformRefinementZone<3>& urz, int refinement);
template std::uint64_t refinement_memory_estimate<3>(const StructuredGrid<3>& grid, const UniformRefinementZone<3>& urz,
                                                     bool smoothing, int refinement);

template LevelGrid<3> level_grid<3>(const Mesh<3>&, const UniformRefinementZone<3>&);
template bool nests<3>(const UniformRefinementZone<3>&, const Index<3>&, int);
template UniformRefinementZone<3> children<3>(const UniformRefinementZone<3>&);
template std::optional<Index<3>> nesting_violation<3>(const UniformRefinementZone<3>&,
                                                       const UniformRefinementZone<3>&, int);
template LeveledMesh<3> compose_levels<3>(const std::vector<LevelInput<3>>&);

}  // namespace pillow
