#pragma once
/// @file step_pictures.hpp
/// The 2D algorithm drawn step by step, as the thesis's Figs. 2-2 to 2-11 do:
/// the grid with Ω_URZ shaded, then for each processed slice pair its shrink
/// set S highlighted and the mesh after its pillow, then the final mesh with
/// each transition-zone element coloured by how many elements its original
/// cell became (thesis §2.2, "Note on number of hexes refined"). One SVG
/// polygon per element (corners 0, 1, 3, 2 of Cube<2>: counter-clockwise).

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "../common/io/svg.hpp"
#include "../common/kernel/mesh.hpp"
#include "../common/kernel/uniform_refinement_zone.hpp"

namespace pillow {

/// Fill colours of the pictures.
namespace palette {
inline const char* plain = "#ffffff";
inline const char* urz = "#9ecae1";         ///< elements of Ω_URZ cells
inline const char* shrink_set = "#fdae6b";  ///< the shrink set S being selected
inline const char* created = "#a1d99b";     ///< elements the last pillow made
/// Transition-zone cells by the number of elements they became (2, 3, ...).
inline std::string by_count(std::size_t n) {
  static const char* c[] = {"#ffffff", "#ffffff", "#fee6ce", "#fdd0a2", "#fdae6b", "#fd8d3c", "#f16913", "#d94801", "#a63603", "#7f2704"};
  return c[std::min<std::size_t>(n, 9)];
}
}  // namespace palette

/// One legend entry: a colour and what it means.
struct LegendEntry {
  std::string fill, label;
};

/// The SVG of a 2D mesh, element e filled with fills[e].
/// @param fills    one colour per element.
/// @param caption  lines drawn under the title.
/// @post the document holds exactly mesh.element_count() polygons; the root
///       carries data-elements="N".
inline std::string mesh_svg(const Mesh<2>& mesh, const std::vector<std::string>& fills, const std::string& title,
                            const std::vector<std::string>& caption, const std::vector<LegendEntry>& legend) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Point<2>& p : mesh.points()) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double draw = 640, margin = 20, top = 30 + 20.0 * static_cast<double>(caption.size());
  const double scale = draw / std::max(x1 - x0, y1 - y0);
  const double width = 2 * margin + scale * (x1 - x0) + 170, height = top + margin + scale * (y1 - y0);
  io::Svg svg(width, std::max(height, top + 30 + 22.0 * static_cast<double>(legend.size())));
  svg.text(margin, 22, title, 16, "bold");
  for (std::size_t k = 0; k < caption.size(); ++k) svg.text(margin, 44 + 20.0 * static_cast<double>(k), caption[k], 13);
  auto px = [&](const Point<2>& p) { return std::make_pair(margin + scale * (p.x() - x0), top + scale * (y1 - p.y())); };
  const double stroke = std::clamp(scale / 60, 0.4, 1.2);
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const auto& v = mesh.element(e);
    svg.polygon({px(mesh.x(v[0])), px(mesh.x(v[1])), px(mesh.x(v[3])), px(mesh.x(v[2]))}, fills[static_cast<std::size_t>(e)], "#222222", stroke,
                " data-element=\"" + std::to_string(e) + "\"");
  }
  const double lx = 2 * margin + scale * (x1 - x0);
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double y = top + 22.0 * static_cast<double>(k);
    svg.rect(lx, y, 16, 16, legend[k].fill, "#222222");
    svg.text(lx + 22, y + 13, legend[k].label, 12);
  }
  return svg.str(title, " data-elements=\"" + std::to_string(mesh.element_count()) + "\"");
}

/// Fills: Ω_URZ elements, the rest plain, `highlight` (sorted) in `colour`.
inline std::vector<std::string> role_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, const std::vector<ElementId>& highlight,
                                           const char* colour) {
  std::vector<std::string> f(static_cast<std::size_t>(mesh.element_count()));
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const bool h = std::binary_search(highlight.begin(), highlight.end(), e);
    f[static_cast<std::size_t>(e)] = h ? colour : urz.contains(mesh.info(e).cell) ? palette::urz : palette::plain;
  }
  return f;
}

/// Fills of the final mesh: Ω_URZ elements, and every other element by the
/// number of elements its original cell became; with the legend entries.
inline std::vector<std::string> count_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz, std::vector<LegendEntry>& legend) {
  std::vector<std::string> f(static_cast<std::size_t>(mesh.element_count()));
  std::map<std::size_t, std::int64_t> cells_by_count;
  for (std::int64_t c = 0; c < mesh.grid().cell_count(); ++c)
    if (!urz.contains(c)) ++cells_by_count[mesh.elements_of_cell(c).size()];
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const std::int64_t c = mesh.info(e).cell;
    f[static_cast<std::size_t>(e)] = urz.contains(c) ? palette::urz : palette::by_count(mesh.elements_of_cell(c).size());
  }
  legend.push_back({palette::urz, "Ω_URZ: 4 each"});
  for (const auto& [n, cells] : cells_by_count)
    if (n > 1) legend.push_back({palette::by_count(n), "became " + std::to_string(n) + ": " + std::to_string(cells) + " cells"});
  return f;
}

}  // namespace pillow
