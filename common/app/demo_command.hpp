#pragma once
/// @file demo_command.hpp
/// `pillowref demo -o DIR`: the main job on the built-in examples: the
/// thesis's 2D figures and the five Table 3-1 shapes refined with
/// Alternative D (meshes and JSON summaries), each 3D mesh checked as
/// someone else's would be (`pillowref check`), and the 2D example step by
/// step (`pillowref demo2d`).

#include <ostream>
#include <string>

namespace pillow::app {

/// @return 0 when every run and every check passed, else the worst status.
int run_demo(const std::string& dir, std::ostream& out);

}  // namespace pillow::app
