/// @file front_end_3d.cpp
/// The hex (D = 3) front end: the Table 3-1 and Table 4-1 regions as named shapes, the rest of
/// the command line is compiled for D = 3 in common/app/app3.cpp.

#include "../common/app/named_shapes.hpp"
#include "table_3_1_shapes.hpp"
#include "table_4_1_shapes.hpp"

namespace pillow::app {

template <>
std::vector<Shape<3>> named_shapes<3>() {
  std::vector<Shape<3>> shapes = table_3_1_shapes();
  for (Shape<3>& s : table_4_1_shapes()) shapes.push_back(std::move(s));
  return shapes;
}

}  // namespace pillow::app
