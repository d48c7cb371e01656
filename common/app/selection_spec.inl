#pragma once
/// @file selection_spec.inl
/// Bodies of selection_spec.hpp: selections, cell files and node files in a grid.

#include "selection_spec.hpp"

namespace pillow::app {

template <int D>
void apply_selection(const std::string& spec, bool on, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  const std::string where = (on ? "--select " : "--unselect ") + io::printable(spec, 80);  // for messages
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw std::invalid_argument(where + ": expected box:... or sphere:...");
  const std::string kind = spec.substr(0, colon), body = spec.substr(colon + 1);
  if (kind == "box") {
    const auto axes = split(body, ',');
    if (static_cast<int>(axes.size()) != D)
      throw std::invalid_argument(where + ": a " + std::to_string(D) + "D box needs " + std::to_string(D) +
                                  " ranges lo:hi");
    Index<D> lo{}, hi{};
    for (int d = 0; d < D; ++d) {
      const auto r = split(axes[d], ':');
      if (r.size() != 2) throw std::invalid_argument(where + ": range " + io::excerpt(axes[d]) + " is not lo:hi");
      const long a = parse_integer(r[0], where), b = parse_integer(r[1], where);
      if (a < 0 || b > grid.extent(d) || a >= b)
        throw std::invalid_argument(where + ": range " + io::printable(axes[d], 40) + " on axis " +
                                    std::to_string(d + 1) +
                                    " must satisfy 0 <= lo < hi <= " + std::to_string(grid.extent(d)));
      lo[d] = static_cast<int>(a);
      hi[d] = static_cast<int>(b);
    }
    zone.set_box(lo, hi, on);
  } else if (kind == "sphere") {
    const auto v = split(body, ',');
    if (static_cast<int>(v.size()) != D + 1)
      throw std::invalid_argument(where + ": a " + std::to_string(D) + "D sphere needs " + std::to_string(D) +
                                  " centre coordinates and a radius");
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

template <int D>
void apply_cell_text(const std::string& name, const std::string& text, const StructuredGrid<D>& grid,
                     UniformRefinementZone<D>& zone) {
  for_each_data_line_in(name, text, [&](const std::vector<std::string>& tok, const std::string& where) {
    if (static_cast<int>(tok.size()) != D)
      throw std::invalid_argument(where + ": expected " + std::to_string(D) + " cell indices, got " +
                                  std::to_string(tok.size()));
    Index<D> c{};
    for (int d = 0; d < D; ++d) {
      const long v = parse_integer(tok[d], where);
      if (v < 0 || v >= grid.extent(d))
        throw std::invalid_argument(where + ": cell index " + io::printable(tok[d], 40) + " on axis " +
                                    std::to_string(d + 1) + " is outside 0.." + std::to_string(grid.extent(d) - 1));
      c[d] = static_cast<int>(v);
    }
    zone.set(c, true);
  });
}

template <int D>
void apply_cell_file(const std::string& path, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  apply_cell_text<D>(path, io::read_text_file(path, "cell file"), grid, zone);
}

template <int D>
std::vector<Point<D>> parse_node_text(const std::string& name, const std::string& text, std::int64_t expected) {
  std::vector<Point<D>> out;
  for_each_data_line_in(name, text, [&](const std::vector<std::string>& tok, const std::string& where) {
    if (static_cast<int>(tok.size()) != D)
      throw std::invalid_argument(where + ": expected " + std::to_string(D) + " coordinates, got " +
                                  std::to_string(tok.size()));
    if (static_cast<std::int64_t>(out.size()) >= expected)
      throw std::invalid_argument(where + ": the grid has " + std::to_string(expected) +
                                  " nodes but the file gives more");
    Point<D> p;
    for (int d = 0; d < D; ++d) {
      p[d] = parse_real(tok[d], where);
      if (!std::isfinite(p[d]))
        throw std::invalid_argument(where + ": coordinate " + io::excerpt(tok[d]) + " is not a finite number");
      if (!(std::abs(p[d]) <= kMaxCoordinate))
        throw std::invalid_argument(where + ": coordinate " + io::excerpt(tok[d]) + " is beyond +-" +
                                    check::number(kMaxCoordinate) + " (the corner Jacobians would overflow)");
    }
    out.push_back(p);
  });
  if (static_cast<std::int64_t>(out.size()) != expected)
    throw std::invalid_argument(name + ": the grid has " + std::to_string(expected) + " nodes but the file gives " +
                                std::to_string(out.size()));
  return out;
}

template <int D>
std::vector<Point<D>> read_node_file(const std::string& path, std::int64_t expected) {
  return parse_node_text<D>(path, io::read_text_file(path, "node file"), expected);
}

}  // namespace pillow::app
