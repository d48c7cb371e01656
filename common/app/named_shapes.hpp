#pragma once
/// @file named_shapes.hpp
/// The built-in shapes a front end offers by name (`--shape NAME`): the
/// thesis's 2D figures (src2d/) and Table 3-1 regions (src3d/).

#include <vector>

#include "../kernel/shape.hpp"

namespace pillow::app {

/// Defined by the front end of dimension D.
template <int D>
std::vector<Shape<D>> named_shapes();

}  // namespace pillow::app
