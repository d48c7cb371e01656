// src2d/step_pictures.hpp: the 2D step SVG holds one polygon per element.
#include <doctest/doctest.h>

#include <memory>

#include "src2d/step_pictures.hpp"

using namespace pillow;
namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("step picture: one polygon per element, legend as rectangles") {
  const StructuredGrid<2> grid({5, 3});
  const Mesh<2> mesh(std::make_shared<const StructuredGrid<2>>(grid));
  UniformRefinementZone<2> z(grid.extents());
  z.set_box({1, 1}, {3, 2}, true);
  const std::string svg = mesh_svg(mesh, role_fills(mesh, z, {}, palette::urz), "t", {"c"}, {{palette::urz, "Ω_URZ"}});
  CHECK(count(svg, "<polygon") == 15);
  CHECK(count(svg, "fill=\"" + std::string(palette::urz) + "\"") == 2 + 1);  // two Ω_URZ cells and the legend swatch
  CHECK(svg.find("data-elements=\"15\"") != std::string::npos);
}
