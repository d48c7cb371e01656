/// @file kernel2.cpp
/// The kernel compiled for D = 2: every template of common/kernel/ instantiated once.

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

template class StructuredGrid<2>;
template CornerPoints<2> grid_cell_corners<2>(const StructuredGrid<2>&, std::int64_t);
template struct LinearisedCellDepth<2>;
template double depth_in_grid_cell<2>(const StructuredGrid<2>&, const Point<2>&, std::int64_t);
template class UniformRefinementZone<2>;
template class Mesh<2>;
template BoundaryPlane boundary_plane_of_facet<2>(const Mesh<2>&, ElementId, int);
template Point<2> inward_corner_normal<2>(const Mesh<2>&, ElementId, int, int, const Point<2>&);
template Point<2> inward_facet_normal<2>(const Mesh<2>&, ElementId, int);
template SurfaceCones<2> surface_cones<2>(const Mesh<2>& mesh, const std::vector<Facet>& surface);
template std::vector<Facet> pillow_surface<2>(const Mesh<2>& mesh, const std::vector<ElementId>& s, const Marks& in_s,
                                              const SlicePair& pair);
template SurfaceDefects surface_defects<2>(const Mesh<2>& mesh, const std::vector<Facet>& faces, bool check_saddles);
template ShrinkSet select_shrink_set<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, const SlicePair& pair,
                                        const std::vector<std::int64_t>& candidate_cells, int pass, RefinementRule rule,
                                        const ShrinkSetOptions& opt, Marks& marks);
template std::vector<Point<2>> structured_steps<2>(const Mesh<2>& mesh, const std::vector<ElementId>& shrink_set,
                                                   const std::vector<Facet>& surface, const SurfaceCones<2>& cones,
                                                   const std::vector<unsigned>& cell_fixed);
template std::vector<unsigned> cell_fixed_axes<2>(const Mesh<2>& mesh, const std::vector<ElementId>& shrink_set,
                                                  const SurfaceCones<2>& cones);
template int place_duplicates<2>(Mesh<2>& mesh, std::vector<Duplicate<2>>& dups, const std::vector<ElementId>& affected,
                                 const PlacementOptions& opt);
template int repair_low_elements<2>(Mesh<2>& mesh, const PlacementOptions& opt);
template int place_worst_patches<2>(Mesh<2>& mesh);
template PillowResult pillow<2>(Mesh<2>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement);
template std::vector<int> pass_axes<2>(const RefinementOptions&);
template RefinementResult<2> two_refine<2>(std::shared_ptr<const StructuredGrid<2>>, const UniformRefinementZone<2>&,
                                           const RefinementOptions&, const RefinementObserver<2>&,
                                           const std::optional<CellWindow<2>>&);
template CellWindow<2> window_around<2>(const UniformRefinementZone<2>&, int);
template std::vector<CellWindow<2>> windows_to_try<2>(const UniformRefinementZone<2>&);
template bool window_held<2>(const RefinementResult<2>&);
template RefinementResult<2> two_refine_on_window<2>(std::shared_ptr<const StructuredGrid<2>>,
                                                     const UniformRefinementZone<2>&, const RefinementOptions&,
                                                     const std::function<RefinementObserver<2>(int)>&,
                                                     const BeforeWindow<2>&);
template ElementId whole_element<2>(const Mesh<2>&, ElementId);
template NodeId whole_node<2>(const Mesh<2>&, NodeId);
template WholeMesh<2> whole_mesh<2>(const Mesh<2>&);
template std::uint64_t window_memory_estimate<2>(const StructuredGrid<2>&, const UniformRefinementZone<2>&,
                                                 const CellWindow<2>&, bool, int);
template std::int64_t halo_cells<2>(const UniformRefinementZone<2>& urz, int radius);
template std::int64_t element_estimate<2>(const StructuredGrid<2>& grid, const UniformRefinementZone<2>& urz, int refinement);
template std::uint64_t refinement_memory_estimate<2>(const StructuredGrid<2>& grid, const UniformRefinementZone<2>& urz,
                                                     bool smoothing, int refinement);

template LevelGrid<2> level_grid<2>(const Mesh<2>&, const UniformRefinementZone<2>&);
template bool nests<2>(const UniformRefinementZone<2>&, const Index<2>&, int);
template UniformRefinementZone<2> children<2>(const UniformRefinementZone<2>&);
template std::optional<Index<2>> nesting_violation<2>(const UniformRefinementZone<2>&,
                                                       const UniformRefinementZone<2>&, int);
template LeveledMesh<2> compose_levels<2>(const std::vector<LevelInput<2>>&);

}  // namespace pillow
