/// @file front_end_2d.cpp
/// The quad (D = 2) front end: the thesis's 2D figures as named shapes, and
/// the generic commands instantiated for D = 2.

#include "../common/app/refine_command.hpp"
#include "thesis_figures.hpp"

namespace pillow::app {

template <>
std::vector<Shape<2>> named_shapes<2>() {
  return thesis_figures_2d();
}

template int run_refine<2>(const RefineRequest&, std::ostream&);

}  // namespace pillow::app
