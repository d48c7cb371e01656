#pragma once
/// @file conformance_case_files.hpp
/// The files of one conformance-kit case (README "Conformance kit"):
/// `input.json` (the grid, the options, the commands that reproduce the
/// reference), `cells.txt` (the selected cells, `i j [k]` a line, 0-based),
/// `nodes.txt` (when the grid is not uniform), `answers.json` (the reference
/// answers) and `elements_per_cell.txt` (every original cell: its index,
/// whether it is selected, the elements whose centroid it holds, the
/// elements whose original_cell it is, its pattern signature).
/// Written by `pillowref suite`, read by `pillowref diff --case`.

#include <filesystem>
#include <string>
#include <vector>

#include "refine_command.hpp"
#include "summary.hpp"

namespace pillow::app {

struct CaseInput {
  std::string name, description;
  std::vector<int> grid;                ///< cells per axis
  bool nodes = false;                   ///< nodes.txt holds the node coordinates (else unit spacing)
  std::vector<std::vector<int>> cells;  ///< the selected cells, lexicographic (axis 1 fastest)
  char alternative = 'D';
  std::vector<int> axes;                ///< pass axes in order, 1-based
  int pair_offset = 0;
  bool whole_cell = false;
  bool saddle_repair = true;
  int refinement = 2;                   ///< 2 or 3
};

/// One original cell of the reference, for elements_per_cell.txt.
struct CellAnswer {
  std::vector<int> index;
  bool selected = false;
  std::int64_t elements = 0;         ///< elements whose centroid it holds (`pillowref check`'s rule)
  std::int64_t parent_elements = 0;  ///< elements whose original_cell it is (the refinement's bookkeeping)
  std::string pattern;  ///< cell_pattern.hpp's signature, 16 hex digits
};

struct CaseAnswers {
  Summary summary;  ///< of the reference refinement (claims included)
  std::int64_t nodes = 0;
  std::vector<CellAnswer> cells;  ///< every original cell, lexicographic
};

/// Write `text` to `path` whole or not at all (output_file.hpp).
void write_kit_file(const std::filesystem::path& path, const std::string& text);

/// input.json and cells.txt.
void write_case_input(const std::filesystem::path& dir, const CaseInput& in);
/// answers.json and elements_per_cell.txt.
void write_case_answers(const std::filesystem::path& dir, const CaseAnswers& a);

/// The request that reproduces a case's reference (grid, nodes.txt,
/// cells.txt and the options of its input.json), for `diff --case`.
/// @throws std::invalid_argument with one line naming the file on a missing or malformed case.
RefineRequest read_case_request(const std::filesystem::path& dir);

}  // namespace pillow::app
