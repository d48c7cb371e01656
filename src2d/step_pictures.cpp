/// @file step_pictures.cpp
/// The 2D step pictures (step_pictures.hpp).

#include "step_pictures.hpp"

namespace pillow {

std::string palette::by_count(std::size_t n) {
  static const char* c[] = {"#ffffff", "#ffffff", "#fee6ce", "#fdd0a2", "#fdae6b",
                            "#fd8d3c", "#f16913", "#d94801", "#a63603", "#7f2704"};
  return c[std::min<std::size_t>(n, 9)];
}

std::string mesh_svg(const Mesh<2>& mesh, const std::vector<std::string>& fills, const std::string& title,
                     const std::vector<std::string>& caption, const std::vector<LegendEntry>& legend) {
  return mesh_svg(mesh.points(), mesh.elements(), fills, title, caption, legend);
}

std::string mesh_svg(const std::vector<Point<2>>& points, const std::vector<std::array<NodeId, 4>>& elements,
                     const std::vector<std::string>& fills, const std::string& title,
                     const std::vector<std::string>& caption, const std::vector<LegendEntry>& legend) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Point<2>& p : points) {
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
  auto px = [&](const Point<2>& p) {
    return std::make_pair(margin + scale * (p.x() - x0), top + scale * (y1 - p.y()));
  };
  const double stroke = std::clamp(scale / 60, 0.4, 1.2);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& v = elements[e];
    svg.polygon({px(points[v[0]]), px(points[v[1]]), px(points[v[3]]), px(points[v[2]])}, fills[e], "#222222", stroke,
                " data-element=\"" + std::to_string(e) + "\"");
  }
  const double lx = 2 * margin + scale * (x1 - x0);
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double y = top + 22.0 * static_cast<double>(k);
    svg.rect(lx, y, 16, 16, legend[k].fill, "#222222");
    svg.text(lx + 22, y + 13, legend[k].label, 12);
  }
  return svg.str(title, " data-elements=\"" + std::to_string(elements.size()) + "\"");
}

std::vector<std::string> role_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz,
                                    const std::vector<ElementId>& highlight, const char* colour) {
  std::vector<std::string> f(static_cast<std::size_t>(mesh.element_count()));
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const bool h = std::binary_search(highlight.begin(), highlight.end(), e);
    f[static_cast<std::size_t>(e)] = h ? colour : urz.contains(mesh.info(e).cell) ? palette::urz : palette::plain;
  }
  return f;
}

std::vector<std::string> count_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz,
                                     std::vector<LegendEntry>& legend) {
  std::vector<std::string> f(static_cast<std::size_t>(mesh.element_count()));
  std::map<std::size_t, std::int64_t> cells_by_count;
  for (std::int64_t c = 0; c < mesh.grid().cell_count(); ++c)
    if (!urz.contains(c)) ++cells_by_count[mesh.elements_of_cell(c).size()];
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const std::int64_t c = mesh.info(e).cell;
    f[static_cast<std::size_t>(e)] =
        urz.contains(c) ? palette::urz : palette::by_count(mesh.elements_of_cell(c).size());
  }
  legend.push_back({palette::urz, "Ω_URZ: 4 each"});
  for (const auto& [n, cells] : cells_by_count)
    if (n > 1)
      legend.push_back({palette::by_count(n), "became " + std::to_string(n) + ": " + std::to_string(cells) + " cells"});
  return f;
}

}  // namespace pillow
