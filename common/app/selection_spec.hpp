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
#include "../io/printable.hpp"
#include "../io/text_file.hpp"
#include "../kernel/structured_grid.hpp"
#include "../kernel/uniform_refinement_zone.hpp"

namespace pillow::app {

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

/// Parse all of s as a number of type T (long or double), or throw naming `what`.
template <class T>
T parse_number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  T v{};
  try {
    if constexpr (std::is_integral_v<T>) v = std::stol(s, &used);
    else v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw std::invalid_argument(what + ": " + io::excerpt(s) + " is not " + (std::is_integral_v<T> ? "an integer" : "a number"));
  return v;
}
inline long parse_integer(const std::string& s, const std::string& what) { return parse_number<long>(s, what); }
inline double parse_real(const std::string& s, const std::string& what) { return parse_number<double>(s, what); }

/// Parse "12x12x12" into extents; the number of factors is the dimension.
inline std::vector<int> parse_grid_extents(const std::string& s) {
  const std::string shown = io::printable(s, 80);  // for messages
  const auto parts = split(s, 'x');
  if (parts.size() != 2 && parts.size() != 3) throw std::invalid_argument("--grid " + shown + ": give two (2D) or three (3D) extents, e.g. 12x12x12");
  std::vector<int> out;
  for (const auto& p : parts) {
    const long v = parse_integer(p, "--grid " + shown);
    if (v < 1 || v > 100000) throw std::invalid_argument("--grid " + shown + ": every extent must be between 1 and 100000");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

/// Apply one selection spec to the zone (on = select, off = unselect).
template <int D>
void apply_selection(const std::string& spec, bool on, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  const std::string where = (on ? "--select " : "--unselect ") + io::printable(spec, 80);  // for messages
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw std::invalid_argument(where + ": expected box:... or sphere:...");
  const std::string kind = spec.substr(0, colon), body = spec.substr(colon + 1);
  if (kind == "box") {
    const auto axes = split(body, ',');
    if (static_cast<int>(axes.size()) != D) throw std::invalid_argument(where + ": a " + std::to_string(D) + "D box needs " + std::to_string(D) + " ranges lo:hi");
    Index<D> lo{}, hi{};
    for (int d = 0; d < D; ++d) {
      const auto r = split(axes[d], ':');
      if (r.size() != 2) throw std::invalid_argument(where + ": range " + io::excerpt(axes[d]) + " is not lo:hi");
      const long a = parse_integer(r[0], where), b = parse_integer(r[1], where);
      if (a < 0 || b > grid.extent(d) || a >= b)
        throw std::invalid_argument(where + ": range " + io::printable(axes[d], 40) + " on axis " + std::to_string(d + 1) + " must satisfy 0 <= lo < hi <= " + std::to_string(grid.extent(d)));
      lo[d] = static_cast<int>(a);
      hi[d] = static_cast<int>(b);
    }
    zone.set_box(lo, hi, on);
  } else if (kind == "sphere") {
    const auto v = split(body, ',');
    if (static_cast<int>(v.size()) != D + 1) throw std::invalid_argument(where + ": a " + std::to_string(D) + "D sphere needs " + std::to_string(D) + " centre coordinates and a radius");
    Point<D> c;
    for (int d = 0; d < D; ++d) c[d] = parse_real(v[d], where);
    const double r = parse_real(v[D], where);
    if (!(r > 0)) throw std::invalid_argument(where + ": the radius must be positive");
    for (std::int64_t id = 0; id < grid.cell_count(); ++id) {
      const Index<D> ci = grid.cell_index(id);
      Point<D> p;
      for (int d = 0; d < D; ++d) p[d] = ci[d] + 0.5;
      if ((grid.map(p) - c).norm() < r) zone.set(id, on);
    }
  } else {
    throw std::invalid_argument(where + ": unknown selection kind " + io::excerpt(kind) + " (box or sphere)");
  }
}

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
void apply_cell_text(const std::string& name, const std::string& text, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  for_each_data_line_in(name, text, [&](const std::vector<std::string>& tok, const std::string& where) {
    if (static_cast<int>(tok.size()) != D) throw std::invalid_argument(where + ": expected " + std::to_string(D) + " cell indices, got " + std::to_string(tok.size()));
    Index<D> c{};
    for (int d = 0; d < D; ++d) {
      const long v = parse_integer(tok[d], where);
      if (v < 0 || v >= grid.extent(d))
        throw std::invalid_argument(where + ": cell index " + io::printable(tok[d], 40) + " on axis " + std::to_string(d + 1) + " is outside 0.." + std::to_string(grid.extent(d) - 1));
      c[d] = static_cast<int>(v);
    }
    zone.set(c, true);
  });
}

/// Select the cells listed in a file.
template <int D>
void apply_cell_file(const std::string& path, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  apply_cell_text<D>(path, io::read_text_file(path, "cell file"), grid, zone);
}

/// Node coordinates from `text` (a node file named `name`), one "x y [z]" a
/// line, lexicographic with axis 1 fastest; each finite and within
/// +-kMaxCoordinate (structured_grid.hpp).
template <int D>
std::vector<Point<D>> parse_node_text(const std::string& name, const std::string& text, std::int64_t expected) {
  std::vector<Point<D>> out;
  for_each_data_line_in(name, text, [&](const std::vector<std::string>& tok, const std::string& where) {
    if (static_cast<int>(tok.size()) != D) throw std::invalid_argument(where + ": expected " + std::to_string(D) + " coordinates, got " + std::to_string(tok.size()));
    if (static_cast<std::int64_t>(out.size()) >= expected)
      throw std::invalid_argument(where + ": the grid has " + std::to_string(expected) + " nodes but the file gives more");
    Point<D> p;
    for (int d = 0; d < D; ++d) {
      p[d] = parse_real(tok[d], where);
      if (!std::isfinite(p[d])) throw std::invalid_argument(where + ": coordinate " + io::excerpt(tok[d]) + " is not a finite number");
      if (!(std::abs(p[d]) <= kMaxCoordinate))
        throw std::invalid_argument(where + ": coordinate " + io::excerpt(tok[d]) + " is beyond +-" + check::number(kMaxCoordinate) + " (the corner Jacobians would overflow)");
    }
    out.push_back(p);
  });
  if (static_cast<std::int64_t>(out.size()) != expected)
    throw std::invalid_argument(name + ": the grid has " + std::to_string(expected) + " nodes but the file gives " + std::to_string(out.size()));
  return out;
}

/// Read node coordinates from a file (parse_node_text).
template <int D>
std::vector<Point<D>> read_node_file(const std::string& path, std::int64_t expected) {
  return parse_node_text<D>(path, io::read_text_file(path, "node file"), expected);
}

}  // namespace pillow::app
