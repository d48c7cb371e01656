#pragma once
/// @file suite_command.hpp
/// `pillowref suite -o DIR [--dimension 2|3|both] [--level smoke|full]`:
/// write the conformance kit (issue 18): for each case of
/// conformance_cases.hpp the input as any implementation takes it (grid,
/// node coordinates where not uniform, the selected cells as an `i j [k]`
/// file, the Alternative, the pair offset, the pass axes), the reference
/// output (`reference.vtu`, refined without smoothing) and the reference
/// answers (element count, transition-zone histogram, elements per original
/// cell with each cell's pattern signature, elements added per pass,
/// repairs, the claims that must hold). README "Conformance kit" documents
/// the format. Deterministic: the same version writes the same bytes.

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "conformance_cases.hpp"

namespace pillow::app {

/// The kit's format version (kit.json, every input.json and answers.json):
/// raised whenever a file's meaning changes.
inline constexpr int kKitFormatVersion = 1;

struct SuiteRequest {
  std::string dir;
  int dimension = 0;          ///< 2, 3 or 0 for both
  std::string level = "full";  ///< "smoke" or "full"
  std::string version;        ///< pillowref's version, written into kit.json
};

/// What the kit says of one case, for kit.json and the printed table.
struct CaseRecord {
  std::string name, description;
  int dimension = 0;
  std::int64_t selected_cells = 0, elements = 0;
};

/// Write one case into `case_dir` (an existing, empty folder).
/// @throws std::runtime_error when a claim fails on the reference (a bug of
///         this program, never of the user's input) or a file cannot be written.
template <int D>
CaseRecord write_case(const ConformanceCase& c, const std::filesystem::path& case_dir);

/// `pillowref suite`: the kit is written into a temporary folder beside DIR
/// and renamed onto it when whole, so a failed run leaves no half kit. DIR
/// may be absent, empty, or an earlier kit (which is replaced); anything
/// else is refused.
/// @return 0
int run_suite(const SuiteRequest& q, std::ostream& out);

extern template CaseRecord write_case<2>(const ConformanceCase& c, const std::filesystem::path& case_dir);
extern template CaseRecord write_case<3>(const ConformanceCase& c, const std::filesystem::path& case_dir);

}  // namespace pillow::app
