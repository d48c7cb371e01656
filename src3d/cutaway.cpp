/// @file cutaway.cpp
/// 3D cut-away pictures (cutaway.hpp).

#include "cutaway.hpp"

#include "../common/io/parse_number.hpp"
#include "../common/numerics/facet_normal.hpp"

namespace pillow {

namespace {
/// Red (q <= 0) through yellow (0.5) to green (1).
std::string quality_rgb(double q, double shade) {
  const double t = std::clamp(q, 0.0, 1.0);
  double r = t < 0.5 ? 1.0 : 1.0 - (t - 0.5) * 2 * 0.75;
  double g = t < 0.5 ? 0.25 + t * 2 * 0.65 : 0.9;
  double b = 0.2;
  if (q <= 0) r = 0.55, g = 0, b = 0;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(255 * r * shade), static_cast<int>(255 * g * shade),
                static_cast<int>(255 * b * shade));
  return buf;
}
std::string shaded(int r, int g, int b, double shade) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(r * shade), static_cast<int>(g * shade),
                static_cast<int>(b * shade));
  return buf;
}
}  // namespace

CutPlane parse_cut(const std::string& text) {
  const std::string shown = io::printable(text, 80);  // for messages
  CutPlane c;
  if (text.size() < 3 || (text[0] != 'x' && text[0] != 'y' && text[0] != 'z'))
    throw std::invalid_argument("--cut " + shown + ": expected AXIS<VALUE or AXIS>VALUE, e.g. x<6");
  c.axis = text[0] - 'x';
  if (text[1] != '<' && text[1] != '>')
    throw std::invalid_argument("--cut " + shown + ": expected < or > after the axis");
  c.below = text[1] == '<';
  std::size_t at = 2 + (text[2] == '=');
  const auto value = io::parse_double(std::string_view(text).substr(at));
  if (!value) throw std::invalid_argument("--cut " + shown + ": " + io::excerpt(text.substr(at)) + " is not a number");
  c.value = *value;
  return c;
}

namespace {

using V = Eigen::Vector3d;

/// The orthographic view: the direction toward the camera, the picture's
/// right and up, and the light (from above the camera's right shoulder).
struct View {
  V toward_camera, right, up, light;
  explicit View(const CutawayOptions& opt) {
    const double az = opt.azimuth_degrees * M_PI / 180, el = opt.elevation_degrees * M_PI / 180;
    toward_camera = V(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    right = V(0, 0, 1).cross(toward_camera).normalized();
    up = toward_camera.cross(right);
    light = (toward_camera + 0.6 * up + 0.3 * right).normalized();
  }
};

/// Per element: in the transition zone, i.e. of a non-Ω_URZ original cell
/// that became more than one element (by original_cell), else made by a
/// pillow (created_pass > 0), else not.
std::vector<char> transition_elements(const io::ReadMesh& m) {
  const auto pass = m.cell_data.find("created_pass");
  const auto cell = m.cell_data.find("original_cell");
  std::vector<char> transition(m.cells.size(), 0);
  if (cell != m.cell_data.end()) {
    std::map<double, int> per_cell;
    for (double c : cell->second) ++per_cell[c];
    for (std::size_t e = 0; e < m.cells.size(); ++e) transition[e] = per_cell[cell->second[e]] > 1;
  } else if (pass != m.cell_data.end()) {
    for (std::size_t e = 0; e < m.cells.size(); ++e) transition[e] = pass->second[e] > 0;
  }
  return transition;
}

/// The elements kept by the cut (by centroid) and every element's scaled Jacobian.
void keep_and_measure(const io::ReadMesh& m, const CutawayOptions& opt, std::vector<char>& kept,
                      std::vector<double>& quality, CutawayResult& out) {
  kept.assign(m.cells.size(), 0);
  quality.assign(m.cells.size(), 0);
  for (std::size_t e = 0; e < m.cells.size(); ++e) {
    CornerPoints<3> x;
    V centroid = V::Zero();
    for (int c = 0; c < 8; ++c) {
      x[c] = m.points[static_cast<std::size_t>(m.cells[e][c])];
      centroid += x[c] / 8;
    }
    quality[e] = scaled_jacobian<3>(x);
    kept[e] = !opt.cut ||
              (opt.cut->below ? centroid[opt.cut->axis] < opt.cut->value : centroid[opt.cut->axis] > opt.cut->value);
    out.elements_kept += kept[e];
  }
}

/// The boundary faces of the kept elements: facets whose node set occurs once, as (element, facet).
std::vector<std::pair<std::size_t, int>> boundary_faces(const io::ReadMesh& m, const std::vector<char>& kept) {
  std::map<std::array<std::int64_t, 4>, std::pair<int, std::pair<std::size_t, int>>> faces;
  for (std::size_t e = 0; e < m.cells.size(); ++e) {
    if (!kept[e]) continue;
    for (int f = 0; f < Cube<3>::facets; ++f) {
      std::array<std::int64_t, 4> key;
      for (int k = 0; k < 4; ++k) key[k] = m.cells[e][Cube<3>::facet_corner(f, k)];
      std::sort(key.begin(), key.end());
      auto& slot = faces[key];
      ++slot.first;
      slot.second = {e, f};
    }
  }
  std::vector<std::pair<std::size_t, int>> out;
  for (const auto& [key, value] : faces)
    if (value.first == 1) out.push_back(value.second);
  return out;
}

/// A face to draw: its depth along the view, its corners as a polygon, its colour.
struct Drawn {
  double depth;
  std::array<V, 4> corners;
  std::string fill;
};

/// The nested level a `level` cell value names, clamped to the levels `refine` makes (0..8; not a number: 0).
int level_of(double v) { return std::isfinite(v) ? static_cast<int>(std::clamp(v, 0.0, 8.0)) : 0; }

/// The colour of nested level l (0: cells left whole), lighter to darker blue, then warm.
std::array<int, 3> level_rgb(int l) {
  static const std::array<int, 3> colours[] = {{215, 215, 215}, {170, 200, 235}, {110, 160, 215},
                                               {60, 110, 190},  {245, 150, 70},  {215, 90, 60},
                                               {150, 60, 120},  {90, 150, 90},   {40, 90, 40}};
  return colours[std::clamp(l, 0, 8)];
}

/// The faces that face the camera, shaded (Lambert) and coloured, sorted far to near.
std::vector<Drawn> shaded_faces(const io::ReadMesh& m, const std::vector<std::pair<std::size_t, int>>& faces,
                                const std::vector<double>& quality, const std::vector<char>& transition,
                                const CutawayOptions& opt, const View& view) {
  const auto urz = m.cell_data.find("in_urz");
  const auto level = m.cell_data.find("level");
  std::vector<Drawn> drawn;
  for (const auto& [e, f] : faces) {
    FacetPoints<3> bits;  // the facet's corners in its bit order, and p walking them as a polygon
    for (int k = 0; k < 4; ++k) bits[k] = m.points[static_cast<std::size_t>(m.cells[e][Cube<3>::facet_corner(f, k)])];
    std::array<V, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = bits[gray(k)];
    V centre = (p[0] + p[1] + p[2] + p[3]) / 4;
    V cell_centre = V::Zero();
    for (int c = 0; c < 8; ++c) cell_centre += m.points[static_cast<std::size_t>(m.cells[e][c])] / 8;
    V normal = facet_mean_normal<3>(bits);
    if (normal.dot(centre - cell_centre) < 0) normal = -normal;
    if (normal.norm() == 0) continue;
    normal.normalize();
    if (normal.dot(view.toward_camera) <= 0) continue;  // faces away from the camera
    const double shade = 0.35 + 0.65 * std::max(0.0, normal.dot(view.light));
    std::string fill;
    if (opt.colour == CutawayColour::Quality) {
      fill = quality_rgb(quality[e], shade);
    } else if (opt.colour == CutawayColour::Level) {
      const auto c = level_rgb(level_of(level->second[e]));
      fill = shaded(c[0], c[1], c[2], shade);
    } else if (urz->second[e] != 0) {
      fill = shaded(110, 160, 215, shade);
    } else if (transition[e]) {
      fill = shaded(245, 150, 70, shade);
    } else {
      fill = shaded(215, 215, 215, shade);
    }
    drawn.push_back({-centre.dot(view.toward_camera), p, fill});
  }
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Drawn& a, const Drawn& b) { return a.depth > b.depth; });  // far first
  return drawn;
}

/// The SVG: the faces in order, fitted to 700 pixels, and the legend.
std::string picture(const std::vector<Drawn>& drawn, const CutawayOptions& opt, const View& view,
                    const std::string& title, std::size_t elements_kept, int deepest_level) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& d : drawn)
    for (const V& p : d.corners) {
      x0 = std::min(x0, p.dot(view.right));
      x1 = std::max(x1, p.dot(view.right));
      y0 = std::min(y0, p.dot(view.up));
      y1 = std::max(y1, p.dot(view.up));
    }
  const double size = 700, margin = 20, top = 40;
  const double scale = drawn.empty() ? 1 : size / std::max(x1 - x0, y1 - y0);
  io::Svg svg(2 * margin + (drawn.empty() ? 0 : scale * (x1 - x0)) + 250,
              top + margin + (drawn.empty() ? 0 : scale * (y1 - y0)) + 20);
  svg.text(margin, 24, title, 15, "bold");
  for (const auto& d : drawn) {
    std::vector<std::pair<double, double>> pts;
    for (const V& p : d.corners)
      pts.emplace_back(margin + scale * (p.dot(view.right) - x0), top + scale * (y1 - p.dot(view.up)));
    svg.polygon(pts, d.fill, "#202020", 0.4);
  }
  const double lx = 2 * margin + scale * (x1 - x0);
  if (opt.colour == CutawayColour::Quality) {
    for (int k = 0; k <= 5; ++k) {
      const double q = k / 5.0;
      svg.rect(lx, top + 22 * k, 16, 16, quality_rgb(q, 1), "#202020");
      svg.text(lx + 22, top + 22 * k + 13, "scaled Jacobian " + std::to_string(q).substr(0, 3), 12);
    }
  } else if (opt.colour == CutawayColour::Level) {
    for (int k = 0; k <= deepest_level; ++k) {
      const auto c = level_rgb(k);
      svg.rect(lx, top + 22 * k, 16, 16, shaded(c[0], c[1], c[2], 1), "#202020");
      svg.text(lx + 22, top + 22 * k + 13, k ? "level " + std::to_string(k) : std::string("cells left whole"), 12);
    }
  } else {
    const char* label[] = {"Ω_URZ elements", "transition zone", "cells left whole"};
    const std::string fill[] = {shaded(110, 160, 215, 1), shaded(245, 150, 70, 1), shaded(215, 215, 215, 1)};
    for (int k = 0; k < 3; ++k) {
      svg.rect(lx, top + 22 * k, 16, 16, fill[k], "#202020");
      svg.text(lx + 22, top + 22 * k + 13, label[k], 12);
    }
  }
  return svg.str(title, " data-faces=\"" + std::to_string(drawn.size()) + "\" data-elements-kept=\"" +
                            std::to_string(elements_kept) + "\"");
}

}  // namespace

CutawayResult cutaway_svg(const io::ReadMesh& m, const CutawayOptions& opt, const std::string& title) {
  if (m.dimension != 3) throw std::invalid_argument("render draws hex meshes; for quads use demo2d");
  if (opt.colour == CutawayColour::Zone && m.cell_data.find("in_urz") == m.cell_data.end())
    throw std::invalid_argument("the mesh has no in_urz cell data (pillowref refine writes it); use --color quality");
  if (opt.colour == CutawayColour::Level && m.cell_data.find("level") == m.cell_data.end())
    throw std::invalid_argument("the mesh has no level cell data (refine --level and adapt write it); use --color quality");
  const View view(opt);
  CutawayResult out;
  std::vector<char> kept;
  std::vector<double> quality;
  keep_and_measure(m, opt, kept, quality, out);
  const std::vector<Drawn> drawn = shaded_faces(m, boundary_faces(m, kept), quality, transition_elements(m), opt, view);
  out.faces_drawn = drawn.size();
  int deepest = 0;
  if (const auto level = m.cell_data.find("level"); level != m.cell_data.end())
    for (double l : level->second) deepest = std::max(deepest, level_of(l));
  out.svg = picture(drawn, opt, view, title, out.elements_kept, deepest);
  return out;
}

}  // namespace pillow
