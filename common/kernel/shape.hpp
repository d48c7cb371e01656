#pragma once
/// @file shape.hpp
/// A named test region: a grid and Ω_URZ as selected and unselected boxes
/// (thesis Table 3-1 shapes, Figs. 1-3 to 1-5).

#include <string>
#include <vector>

#include "structured_grid.hpp"
#include "uniform_refinement_zone.hpp"

namespace pillow {

template <int D>
struct ShapeBox {
  Index<D> lo, hi;  ///< half-open cell range
  bool select = true;
};

template <int D>
struct Shape {
  std::string name;
  std::string description;
  Index<D> grid;
  std::vector<ShapeBox<D>> boxes;

  UniformRefinementZone<D> zone() const {
    UniformRefinementZone<D> z(grid);
    for (const auto& b : boxes) z.set_box(b.lo, b.hi, b.select);
    return z;
  }
};

}  // namespace pillow
