#pragma once
/// @file diff_command.hpp
/// `pillowref diff THEIRS [REFERENCE] (--case DIR/CASE | --grid … [--nodes …]
/// [--select … | --select-file …]) [--json REPORT]`: another
/// implementation's refinement against the reference, original cell by
/// original cell (check/external/refinement_diff.hpp). With --case the grid,
/// nodes, selection and reference come from a conformance-kit case
/// (`pillowref suite`). Exit status 0 for identical topology and two meshes
/// that pass every check, 3 otherwise, 1 on bad input.

#include <iostream>
#include <string>

#include "../check/external/refinement_diff.hpp"
#include "refine_command.hpp"

namespace pillow::app {

struct DiffRequest {
  std::string theirs, reference;
  std::string case_dir;  ///< --case: a kit case's folder
  RefineRequest region;  ///< --grid/--nodes/--select/--unselect/--select-file/--shape, as check takes them
  std::string json;
  check::CellAssignment by = check::CellAssignment::Centroid;  ///< --by
  check::MeshCheckOptions options;
  std::size_t listed = 20;
  std::string max_memory;
  bool allow_special_files = false;
};

template <int D>
check::DiffReport diff_report_d(const DiffRequest& q, const RefineRequest& region, const io::ReadMesh& theirs,
                                const std::string& reference_file, const io::ReadMesh& reference);

/// `pillowref diff` without printing: the report (and the --json file, written).
/// @throws std::invalid_argument or std::runtime_error with one line on bad input.
check::DiffReport diff_report(const DiffRequest& q);

/// @return 0 identical and valid, 3 otherwise.
int run_diff(const DiffRequest& q, std::ostream& out);

extern template check::DiffReport diff_report_d<2>(const DiffRequest&, const RefineRequest&, const io::ReadMesh&,
                                                   const std::string&, const io::ReadMesh&);
extern template check::DiffReport diff_report_d<3>(const DiffRequest&, const RefineRequest&, const io::ReadMesh&,
                                                   const std::string&, const io::ReadMesh&);

}  // namespace pillow::app
