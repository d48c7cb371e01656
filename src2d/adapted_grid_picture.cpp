/// @file adapted_grid_picture.cpp
/// A 2D adapted overlay grid drawn with each element coloured by its nested
/// level (front_ends.hpp; `pillowref demo`).

#include <stdexcept>

#include "../common/app/front_ends.hpp"
#include "step_pictures.hpp"

namespace pillow::app {

std::string adapted_grid_svg(const io::ReadMesh& m, const std::string& title, const std::vector<std::string>& caption) {
  const auto level = m.cell_data.find("level");
  if (m.dimension != 2 || level == m.cell_data.end())
    throw std::invalid_argument("adapted_grid_svg: a quad mesh with a level cell array (adapt writes one)");
  // Level 0 (cells left whole) white, then deeper blues.
  static const char* fill[] = {"#ffffff", "#deebf7", "#9ecae1", "#4292c6", "#08519c", "#08306b", "#041a3d"};
  std::vector<Point<2>> points;
  for (const auto& p : m.points) points.emplace_back(p.x(), p.y());
  std::vector<std::array<NodeId, 4>> elements;
  std::vector<std::string> fills;
  int deepest = 0;
  for (std::size_t e = 0; e < m.cells.size(); ++e) {
    std::array<NodeId, 4> v;
    for (int c = 0; c < 4; ++c) v[c] = static_cast<NodeId>(m.cells[e][c]);
    elements.push_back(v);
    const int l = std::clamp(static_cast<int>(level->second[e]), 0, 6);
    deepest = std::max(deepest, l);
    fills.emplace_back(fill[l]);
  }
  std::vector<LegendEntry> legend;
  for (int l = 0; l <= deepest; ++l) legend.push_back({fill[l], l ? "level " + std::to_string(l) : "cells left whole"});
  return mesh_svg(points, elements, fills, title, caption, legend);
}

}  // namespace pillow::app
