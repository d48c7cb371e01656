#pragma once
/// @file demo2d.hpp
/// `pillowref demo2d [--grid … --select … | --shape …] -o DIR`: the 2D
/// algorithm (thesis §2.2) step by step as SVG pictures (step_pictures.hpp)
/// and DIR/index.html (step_page.hpp). Steps: the grid with Ω_URZ; for each
/// processed slice pair of each pass, its shrink set, then the mesh after
/// its pillow; the final mesh. So there are 2 + 2 × (processed pairs) steps.

#include <ostream>
#include <string>

#include "../common/app/refine_command.hpp"

namespace pillow::app {

/// @return process exit status (0).
int run_demo2d(const RefineRequest& q, const std::string& dir, std::ostream& out);

}  // namespace pillow::app
