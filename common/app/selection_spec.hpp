#pragma once
/// @file selection_spec.hpp
/// Parsing the user's description of Ω_URZ: `box:a:b,c:d[,e:f]` (half-open
/// cell-index ranges per axis), `sphere:cx,cy[,cz],r` (cells whose centre is
/// inside, physical coordinates), and cell files with one `i j [k]` a line.
/// Every error is one line naming the spec, or the file and line.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "../check/report.hpp"
#include "../io/parse_number.hpp"
#include "../io/printable.hpp"
#include "../io/text_file.hpp"
#include "../kernel/structured_grid.hpp"
#include "../kernel/uniform_refinement_zone.hpp"

namespace pillow::app {

std::vector<std::string> split(const std::string& s, char sep);

/// All of s as a decimal integer (io/parse_number.hpp), or throw naming `what`.
long parse_integer(const std::string& s, const std::string& what);
/// All of s as a real number (io/parse_number.hpp), or throw naming `what`.
double parse_real(const std::string& s, const std::string& what);

/// Parse "12x12x12" into extents; the number of factors is the dimension.
std::vector<int> parse_grid_extents(const std::string& s);

/// Apply one selection spec to the zone (on = select, off = unselect).
template <int D>
void apply_selection(const std::string& spec, bool on, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone);

/// Call fn(tokens, "NAME:LINE") for every non-empty line of `text` ('#'
/// starts a comment); `name` is the file's name for messages.
template <class Fn>
void for_each_data_line_in(const std::string& name, const std::string& text, Fn fn) {
  std::istringstream in(text);
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (!tok.empty()) fn(tok, name + ":" + std::to_string(lineno));
  }
}

/// Call fn(tokens, "FILE:LINE") for every non-empty line of a text file.
/// `what` names the file's kind in messages ("node file", "cell file").
template <class Fn>
void for_each_data_line(const std::string& path, const std::string& what, Fn fn) {
  for_each_data_line_in(path, io::read_text_file(path, what), fn);
}

/// Select the cells listed in `text` (a cell file named `name`), one
/// "i j [k]" a line ('#' starts a comment).
template <int D>
void apply_cell_text(const std::string& name, const std::string& text, const StructuredGrid<D>& grid,
                     UniformRefinementZone<D>& zone);

/// Select the cells listed in a file.
template <int D>
void apply_cell_file(const std::string& path, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone);

/// Node coordinates from `text` (a node file named `name`), one "x y [z]" a
/// line, lexicographic with axis 1 fastest; each finite and within
/// +-kMaxCoordinate (structured_grid.hpp).
template <int D>
std::vector<Point<D>> parse_node_text(const std::string& name, const std::string& text, std::int64_t expected);

/// Read node coordinates from a file (parse_node_text).
template <int D>
std::vector<Point<D>> read_node_file(const std::string& path, std::int64_t expected);

extern template void apply_selection<2>(const std::string& spec, bool on, const StructuredGrid<2>& grid,
                                        UniformRefinementZone<2>& zone);
extern template void apply_selection<3>(const std::string& spec, bool on, const StructuredGrid<3>& grid,
                                        UniformRefinementZone<3>& zone);
extern template void apply_cell_text<2>(const std::string& name, const std::string& text, const StructuredGrid<2>& grid,
                                        UniformRefinementZone<2>& zone);
extern template void apply_cell_text<3>(const std::string& name, const std::string& text, const StructuredGrid<3>& grid,
                                        UniformRefinementZone<3>& zone);
extern template void apply_cell_file<2>(const std::string& path, const StructuredGrid<2>& grid,
                                        UniformRefinementZone<2>& zone);
extern template void apply_cell_file<3>(const std::string& path, const StructuredGrid<3>& grid,
                                        UniformRefinementZone<3>& zone);
extern template std::vector<Point<2>> parse_node_text<2>(const std::string& name, const std::string& text,
                                                         std::int64_t expected);
extern template std::vector<Point<3>> parse_node_text<3>(const std::string& name, const std::string& text,
                                                         std::int64_t expected);
extern template std::vector<Point<2>> read_node_file<2>(const std::string& path, std::int64_t expected);
extern template std::vector<Point<3>> read_node_file<3>(const std::string& path, std::int64_t expected);

}  // namespace pillow::app
