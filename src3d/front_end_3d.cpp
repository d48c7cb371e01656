/// @file front_end_3d.cpp
/// The hex (D = 3) front end: the Table 3-1 regions as named shapes, and the
/// generic commands instantiated for D = 3.

#include "../common/app/refine_command.hpp"
#include "table_3_1_shapes.hpp"

namespace pillow::app {

template <>
std::vector<Shape<3>> named_shapes<3>() {
  return table_3_1_shapes();
}

template int run_refine<3>(const RefineRequest&, std::ostream&);

}  // namespace pillow::app
