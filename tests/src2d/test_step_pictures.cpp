// src2d/step_pictures.hpp: the 2D step SVG holds one polygon per element.
#include <doctest/doctest.h>

#include <memory>

#include "src2d/step_pictures.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;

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
