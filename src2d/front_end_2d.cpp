/// @file front_end_2d.cpp
/// The quad (D = 2) front end: the thesis's 2D figures as named shapes, the rest of
/// the command line is compiled for D = 2 in common/app/app2.cpp.

#include "../common/app/named_shapes.hpp"
#include "thesis_figures.hpp"

namespace pillow::app {

template <>
std::vector<Shape<2>> named_shapes<2>() {
  return thesis_figures_2d();
}

}  // namespace pillow::app
