#pragma once
/// @file refine_command.hpp
/// `pillowref refine`: from a grid and a selection to a refined mesh on disk
/// and a summary. Generic in D; the front ends in src2d/ and src3d/
/// instantiate it.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../check/claims.hpp"
#include "../check/input_grid.hpp"
#include "../check/jacobian.hpp"
#include "../check/smoothing.hpp"
#include "../io/mesh_writer.hpp"
#include "../io/output_file.hpp"
#include "../kernel/memory_estimate.hpp"
#include "../kernel/two_refinement.hpp"
#include "../quality/quality_report.hpp"
#include "../smooth/smooth.hpp"
#include "memory_budget.hpp"
#include "named_shapes.hpp"
#include "nested_refine.hpp"
#include "selection_spec.hpp"
#include "summary.hpp"

namespace pillow::app {

/// Everything `refine` was asked for, as parsed from the command line (the
/// named choices already turned into their enums, once, by the parser).
struct RefineRequest {
  std::vector<int> grid;  ///< extents; empty: take the shape's grid
  std::string nodes_file;
  std::vector<std::string> select, unselect, select_files;
  std::vector<std::string> levels;  ///< --level L:SPEC (nested_refine.hpp); empty: one level
  std::string shape;
  Alternative alternative = Alternative::D;
  std::vector<int> axes;  ///< 1-based as typed
  int pair_offset = 0;
  bool whole_cell = false;
  bool saddle_repair = true;
  bool final_repair = true;  ///< --final-repair: node placement's step 5 (node_placement.hpp)
  bool whole_grid = false;   ///< --whole-grid: materialise every cell (the same output; kernel/refinement_window.hpp)
  int refinement = 2;  ///< --refinement: 2 or 3
  SmoothMethod smooth = SmoothMethod::Optimize;
  std::optional<SmoothScope> smooth_scope;  ///< empty: the method's default
  SmoothObjective smooth_objective = SmoothObjective::MinScaledJacobian;
  int smooth_iterations = 20;
  double smooth_tolerance = 1e-3;
  int threads = 0;  ///< --threads: optimize's threads (0: every core; the output is the same for every count)
  bool metrics = false;
  std::string output;
  bool binary = false;  ///< --binary: .vtk big-endian blocks, .vtu raw appended data
  bool zlib = false;    ///< --zlib: .vtu raw appended data, zlib-compressed (implies --binary)
  std::string summary;
  bool quiet = false;
  std::string max_memory;  ///< --max-memory; empty: the memory available
};

/// Smoothing options of a request. The default scope is the one the issue
/// names for each method: Laplace on the created nodes only, optimisation on
/// every node the boundary rule lets move (README "Smoothing").
SmoothOptions smooth_options(const RefineRequest& q);

/// The encoding of a request's mesh output: text, binary or (.vtu) zlib.
/// @throws std::invalid_argument when --zlib is given for a format other than .vtu.
io::Encoding output_encoding(const RefineRequest& q);

/// Build the grid and Ω_URZ of a request.
/// @param require_selection  throw when no cell is selected (refine); `check` may run without a selection.
template <int D>
std::pair<StructuredGrid<D>, UniformRefinementZone<D>> build_problem(const RefineRequest& q,
                                                                     bool require_selection = true);

template <int D>
RefinementOptions refinement_options(const RefineRequest& q);

/// A refinement with every claim checked, smoothed as asked, its summary and
/// its cell data: what `refine` writes, and what the Python module returns.
template <int D>
struct Refined {
  check::CheckedRefinement<D> checked;  ///< the refinement (its mesh smoothed when asked) and C1-C6
  Summary summary;                      ///< with every claim, S1 and C5 after smoothing among them
  io::CellFields fields;                ///< original_cell, in_urz, created_pass, scaled_jacobian (and the metrics)
  bool ok = false;                      ///< every claim holds
  /// The external check (`pillowref check` on the mesh as written) when it
  /// failed, else nullptr: such a mesh is never written.
  const check::Report* failed_external_check() const {
    for (const check::Report& r : summary.claims)
      if (r.claim == check::Claim::ExternalCheck && !r.ok) return &r;
    return nullptr;
  }
};

/// Refine, check every claim, smooth and measure as asked (no file written).
/// @param how  Materialise::Window: refine on a window around the zone where
///             it gives the whole grid's refinement (kernel/refinement_window.hpp),
///             unless smoothing or metrics are asked for, which take the whole
///             mesh. A windowed result's mesh holds the window only, its fields
///             are empty and its external check is the window's: put_back()
///             makes what a writer needs.
template <int D>
Refined<D> refine_problem(std::shared_ptr<const StructuredGrid<D>> grid, const UniformRefinementZone<D>& zone,
                          const RefinementOptions& opt, const SmoothOptions& sopt, bool metrics,
                          Materialise how = Materialise::WholeGrid, const BeforeWindow<D>& before = {});

/// A windowed refinement's whole mesh, as written: the cells beyond its window
/// put back (whole_mesh()), its cell data, and the external check run again on
/// it, replacing the window's in the summary.
/// @pre r's mesh was made on a window (r.checked.result.mesh.window()).
template <int D>
WholeMesh<D> put_back(Refined<D>& r, const UniformRefinementZone<D>& zone, const RefinementOptions& opt);

/// Run `refine` for dimension D. Writes nothing unless everything succeeded:
/// the mesh and the summary are committed together (output_file.hpp). A mesh
/// that fails the external check (`pillowref check`) is not written at all;
/// the summary is, and one line on `err` names the first violation.
/// @return process exit status: 0 when every claim of the register holds
///         (check/claims.hpp), 3 otherwise.
template <int D>
int run_refine(const RefineRequest& q, std::ostream& out, std::ostream& err);

/// Write what a refinement made: the mesh (unless it fails the external
/// check) and the summary, committed together; the table on `out`.
/// @param q  the outputs' paths, --binary and --quiet.
/// @return 0 when `ok`, else 3.
template <int D>
int commit_refinement(const RefineRequest& q, const io::MeshArrays<D>& mesh, const io::CellFields& fields,
                      const Summary& summary, const check::Report* failed_external_check, bool ok,
                      std::unique_ptr<io::OutputFile> mesh_file, std::unique_ptr<io::OutputFile> summary_file,
                      std::ostream& out, std::ostream& err);

extern template Refined<2> refine_problem<2>(std::shared_ptr<const StructuredGrid<2>>, const UniformRefinementZone<2>&,
                                             const RefinementOptions&, const SmoothOptions&, bool, Materialise,
                                             const BeforeWindow<2>&);
extern template WholeMesh<2> put_back<2>(Refined<2>&, const UniformRefinementZone<2>&, const RefinementOptions&);
extern template Refined<3> refine_problem<3>(std::shared_ptr<const StructuredGrid<3>>, const UniformRefinementZone<3>&,
                                             const RefinementOptions&, const SmoothOptions&, bool, Materialise,
                                             const BeforeWindow<3>&);
extern template WholeMesh<3> put_back<3>(Refined<3>&, const UniformRefinementZone<3>&, const RefinementOptions&);
extern template std::pair<StructuredGrid<2>, UniformRefinementZone<2>> build_problem<2>(const RefineRequest& q,
                                                                                        bool require_selection);
extern template std::pair<StructuredGrid<3>, UniformRefinementZone<3>> build_problem<3>(const RefineRequest& q,
                                                                                        bool require_selection);
extern template RefinementOptions refinement_options<2>(const RefineRequest& q);
extern template RefinementOptions refinement_options<3>(const RefineRequest& q);
extern template int run_refine<2>(const RefineRequest& q, std::ostream& out, std::ostream& err);
extern template int run_refine<3>(const RefineRequest& q, std::ostream& out, std::ostream& err);

}  // namespace pillow::app
