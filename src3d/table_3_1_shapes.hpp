#pragma once
/// @file table_3_1_shapes.hpp
/// The five test regions of thesis Table 3-1 (Figs. 3-4 to 3-8), as SPEC §2
/// places them: inside a larger grid, every axis starting at an even index,
/// with a margin of 4 cells so that no transition zone touches the boundary.

#include <string>
#include <vector>

#include "../common/kernel/shape.hpp"

namespace pillow {

std::vector<Shape<3>> table_3_1_shapes();

}  // namespace pillow
