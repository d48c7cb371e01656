#pragma once
/// @file thesis_figures.hpp
/// The thesis's 2D figures as named shapes: Fig. 1-3 (a 2x2 region), Fig. 1-4
/// (1x1) and Fig. 1-5 (2x1), each in an 8x8 grid of quads, and a larger
/// concave example in the spirit of Fig. 2-2 (the thesis gives that region
/// only as a picture, so this one is ours, not a copy of it).

#include <vector>

#include "../common/kernel/shape.hpp"

namespace pillow {

std::vector<Shape<2>> thesis_figures_2d();

}  // namespace pillow
