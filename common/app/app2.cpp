/// @file app2.cpp
/// The command line compiled for D = 2.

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

template Summary summarize<2>(const RefinementResult<2>& r, const UniformRefinementZone<2>& urz, Alternative alt,
                                   const std::vector<check::Report>* checked);

}  // namespace pillow

namespace pillow::app {

template UniformRefinementZone<2> surface_cells<2>(const StructuredGrid<2>&, const geometry::Solid&,
                                                  const UniformRefinementZone<2>*);
template UniformRefinementZone<2> dilated<2>(const UniformRefinementZone<2>&, int);
template int run_adapt<2>(const AdaptRequest&, std::ostream&, std::ostream&);
template std::uint64_t nested_memory_floor<2>(const Index<2>&, int);
template NestedRefined<2> refine_nested<2>(std::shared_ptr<const StructuredGrid<2>>, const UniformRefinementZone<2>&,
                                           int, const LevelRegion<2>&, const RefinementOptions&, const SmoothOptions&,
                                           bool);
template void apply_selection<2>(const std::string& spec, bool on, const StructuredGrid<2>& grid,
                                 UniformRefinementZone<2>& zone);
template void apply_cell_text<2>(const std::string& name, const std::string& text, const StructuredGrid<2>& grid,
                                 UniformRefinementZone<2>& zone);
template void apply_cell_file<2>(const std::string& path, const StructuredGrid<2>& grid,
                                 UniformRefinementZone<2>& zone);
template std::vector<Point<2>> parse_node_text<2>(const std::string& name, const std::string& text,
                                                  std::int64_t expected);
template std::vector<Point<2>> read_node_file<2>(const std::string& path, std::int64_t expected);
template std::pair<StructuredGrid<2>, UniformRefinementZone<2>> build_problem<2>(const RefineRequest& q,
                                                                                 bool require_selection);
template RefinementOptions refinement_options<2>(const RefineRequest& q);
template Refined<2> refine_problem<2>(std::shared_ptr<const StructuredGrid<2>>, const UniformRefinementZone<2>&,
                                      const RefinementOptions&, const SmoothOptions&, bool, Materialise,
                                      const BeforeWindow<2>&);
template WholeMesh<2> put_back<2>(Refined<2>&, const UniformRefinementZone<2>&, const RefinementOptions&);
template int run_refine<2>(const RefineRequest& q, std::ostream& out, std::ostream& err);
template std::vector<char> original_selection<2>(const CheckRequest& q, const io::ReadMesh& o,
                                                 const check::CubeMesh<2>& om);
template check::MeshCheckReport check_report_d<2>(const CheckRequest& q, const io::ReadMesh& m);
template check::DiffReport diff_report_d<2>(const DiffRequest&, const RefineRequest&, const io::ReadMesh&,
                                            const std::string&, const io::ReadMesh&);
template CaseRecord write_case<2>(const ConformanceCase& c, const std::filesystem::path& case_dir);
template int run_quality_d<2>(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out);

}  // namespace pillow::app
