#pragma once
/// @file check_command.hpp
/// `pillowref check REFINED [--grid … --select … | --shape … | --original
/// ORIGINAL --select …] [--expect 2|3] [--json REPORT]`: every check of
/// check/external/mesh_check.hpp on a mesh from any program, a report naming
/// each violation by the file's element and node ids, exit status 0 only
/// when every check passes (3 otherwise, 1 on bad input).

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../check/external/mesh_check.hpp"
#include "../io/mesh_reader.hpp"
#include "../io/output_file.hpp"
#include "input_mesh.hpp"
#include "refine_command.hpp"

namespace pillow::app {

struct CheckRequest {
  std::string mesh;
  RefineRequest region;  ///< --grid/--shape/--nodes/--select/--unselect/--select-file, as refine takes them
  std::string original;  ///< an original mesh file instead of a grid
  int expect = 2;
  std::string json;
  check::MeshCheckOptions options;
  std::size_t listed = 20;
  std::string max_memory;  ///< --max-memory; empty: the memory available
  bool allow_special_files = false;
};

/// With --original, --select takes cells:LIST (file positions, 0-based,
/// ranges a-b) or sphere:c…,r (cell centroids), --select-file one position a
/// line; with neither, an integer cell array in_urz of the file selects.
template <int D>
std::vector<char> original_selection(const CheckRequest& q, const io::ReadMesh& o, const check::CubeMesh<D>& om);

template <int D>
check::MeshCheckReport check_report_d(const CheckRequest& q, const io::ReadMesh& m);

/// `pillowref check` without printing: the report (and the --json file, written).
/// @throws std::runtime_error or std::invalid_argument with one line on bad input.
check::MeshCheckReport check_report(const CheckRequest& q);

/// `pillowref check`: the report printed. @return 0 when every check passes, 3 otherwise.
int run_check(const CheckRequest& q, std::ostream& out);

extern template std::vector<char> original_selection<2>(const CheckRequest& q, const io::ReadMesh& o,
                                                        const check::CubeMesh<2>& om);
extern template std::vector<char> original_selection<3>(const CheckRequest& q, const io::ReadMesh& o,
                                                        const check::CubeMesh<3>& om);
extern template check::MeshCheckReport check_report_d<2>(const CheckRequest& q, const io::ReadMesh& m);
extern template check::MeshCheckReport check_report_d<3>(const CheckRequest& q, const io::ReadMesh& m);

}  // namespace pillow::app
