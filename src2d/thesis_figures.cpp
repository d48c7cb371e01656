/// @file thesis_figures.cpp
/// The thesis's 2D figures (thesis_figures.hpp).

#include "thesis_figures.hpp"

namespace pillow {

std::vector<Shape<2>> thesis_figures_2d() {
  std::vector<Shape<2>> out;
  out.push_back({"fig-1-3", "Fig. 1-3: a 2x2 region of quads", {8, 8}, {{{2, 2}, {4, 4}, true}}});
  out.push_back({"fig-1-4", "Fig. 1-4: a 1x1 region of quads", {8, 8}, {{{3, 3}, {4, 4}, true}}});
  out.push_back({"fig-1-5", "Fig. 1-5: a 2x1 region of quads", {8, 8}, {{{2, 3}, {4, 4}, true}}});
  out.push_back({"example-2d",
                 "A concave 2D region (an L with a notch), for the step-by-step demonstration",
                 {16, 14},
                 {{{3, 3}, {12, 7}, true}, {{3, 7}, {7, 11}, true}, {{8, 4}, {10, 6}, false}}});
  return out;
}

}  // namespace pillow
