// src2d/step_page.hpp: the page lists every step, with its buttons and keys.
#include <doctest/doctest.h>

#include "src2d/step_page.hpp"

using namespace pillow;

TEST_CASE("step page: every step's picture and title, the buttons and the arrow keys") {
  const std::string page = step_page("Example", {{"step-001.svg", "The grid", "9 cells"}, {"step-002.svg", "After the pillow", "+4 elements"}});
  CHECK(page.find("step-001.svg") != std::string::npos);
  CHECK(page.find("step-002.svg") != std::string::npos);
  CHECK(page.find("After the pillow") != std::string::npos);
  CHECK(page.find("Previous") != std::string::npos);
  CHECK(page.find("Next") != std::string::npos);
  CHECK(page.find("ArrowRight") != std::string::npos);
  CHECK(page.find("<title>") != std::string::npos);
}
