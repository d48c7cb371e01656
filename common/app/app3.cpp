/// @file app3.cpp
/// The command line compiled for D = 3.

#include "adapt_command.inl"
#include "check_command.inl"
#include "diff_command.inl"
#include "nested_refine.inl"
#include "quality_command.inl"
#include "refine_command.inl"
#include "selection_spec.inl"
#include "suite_command.inl"
#include "summary.inl"

namespace pillow {

template Summary summarize<3>(const RefinementResult<3>& r, const UniformRefinementZone<3>& urz, Alternative alt,
                                   const std::vector<check::Report>* checked);

}  // namespace pillow

namespace pillow::app {

template UniformRefinementZone<3> surface_cells<3>(const StructuredGrid<3>&, const geometry::Solid&,
                                                  const UniformRefinementZone<3>*);
template UniformRefinementZone<3> dilated<3>(const UniformRefinementZone<3>&, int);
template int run_adapt<3>(const AdaptRequest&, std::ostream&, std::ostream&);
template std::uint64_t nested_memory_floor<3>(const Index<3>&, int);
template NestedRefined<3> refine_nested<3>(std::shared_ptr<const StructuredGrid<3>>, const UniformRefinementZone<3>&,
                                           int, const LevelRegion<3>&, const RefinementOptions&, const SmoothOptions&,
                                           bool);
template void apply_selection<3>(const std::string& spec, bool on, const StructuredGrid<3>& grid,
                                 UniformRefinementZone<3>& zone);
template void apply_cell_text<3>(const std::string& name, const std::string& text, const StructuredGrid<3>& grid,
                                 UniformRefinementZone<3>& zone);
template void apply_cell_file<3>(const std::string& path, const StructuredGrid<3>& grid,
                                 UniformRefinementZone<3>& zone);
template std::vector<Point<3>> parse_node_text<3>(const std::string& name, const std::string& text,
                                                  std::int64_t expected);
template std::vector<Point<3>> read_node_file<3>(const std::string& path, std::int64_t expected);
template std::pair<StructuredGrid<3>, UniformRefinementZone<3>> build_problem<3>(const RefineRequest& q,
                                                                                 bool require_selection);
template RefinementOptions refinement_options<3>(const RefineRequest& q);
template Refined<3> refine_problem<3>(std::shared_ptr<const StructuredGrid<3>>, const UniformRefinementZone<3>&,
                                      const RefinementOptions&, const SmoothOptions&, bool, Materialise,
                                      const BeforeWindow<3>&);
template WholeMesh<3> put_back<3>(Refined<3>&, const UniformRefinementZone<3>&, const RefinementOptions&);
template int run_refine<3>(const RefineRequest& q, std::ostream& out, std::ostream& err);
template std::vector<char> original_selection<3>(const CheckRequest& q, const io::ReadMesh& o,
                                                 const check::CubeMesh<3>& om);
template check::MeshCheckReport check_report_d<3>(const CheckRequest& q, const io::ReadMesh& m);
template check::DiffReport diff_report_d<3>(const DiffRequest&, const RefineRequest&, const io::ReadMesh&,
                                            const std::string&, const io::ReadMesh&);
template CaseRecord write_case<3>(const ConformanceCase& c, const std::filesystem::path& case_dir);
template int run_quality_d<3>(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out);

}  // namespace pillow::app
