#pragma once
/// @file step_page.hpp
/// DIR/index.html of `pillowref demo2d`: a static page (no server, no
/// network, no script from elsewhere) that steps through the step pictures
/// with Previous/Next buttons and the arrow keys, and shows each step's
/// counts. Opened as index.html?selftest it clicks Next through every step,
/// waits for each picture to load, and writes the outcome into
/// <p id="selftest"> (the browser test reads it with chromium --dump-dom).

#include <string>
#include <vector>

#include "../common/io/svg.hpp"

namespace pillow {

struct StepRecord {
  std::string file;  ///< the SVG, relative to the page
  std::string title;
  std::string counts;  ///< one line of counts
};

std::string step_page(const std::string& heading, const std::vector<StepRecord>& steps);

}  // namespace pillow
