/// @file table_3_1_shapes.cpp
/// The Table 3-1 regions (table_3_1_shapes.hpp).

#include "table_3_1_shapes.hpp"

namespace pillow {

std::vector<Shape<3>> table_3_1_shapes() {
  constexpr int m = 4;  // margin (even)
  auto box = [](Index<3> lo, Index<3> hi) { return ShapeBox<3>{lo, hi, true}; };
  auto cut = [](Index<3> lo, Index<3> hi) { return ShapeBox<3>{lo, hi, false}; };
  std::vector<Shape<3>> out;
  out.push_back({"cube",
                 "Simple cube (Fig. 3-4): 2x2x2 block",
                 {2 + 2 * m, 2 + 2 * m, 2 + 2 * m},
                 {box({m, m, m}, {m + 2, m + 2, m + 2})}});
  out.push_back({"stair",
                 "Stair step (Fig. 3-5): two steps 2 wide (X2), 2 and 4 high (X3), extruded 4 along X1",
                 {4 + 2 * m, 4 + 2 * m, 4 + 2 * m},
                 {box({m, m, m}, {m + 4, m + 2, m + 2}), box({m, m + 2, m}, {m + 4, m + 4, m + 4})}});
  out.push_back({"tripod",
                 "Triple axis (Fig. 3-6): 2x2x2 core plus one 2x2x2 arm along +X1, +X2, +X3",
                 {4 + 2 * m, 4 + 2 * m, 4 + 2 * m},
                 {box({m, m, m}, {m + 2, m + 2, m + 2}), box({m + 2, m, m}, {m + 4, m + 2, m + 2}),
                  box({m, m + 2, m}, {m + 2, m + 4, m + 2}), box({m, m, m + 2}, {m + 2, m + 2, m + 4})}});
  out.push_back({"chopped-odd",
                 "Chopped corner, odd (Fig. 3-7): 6x6x6 block minus a 3x3x3 corner",
                 {6 + 2 * m, 6 + 2 * m, 6 + 2 * m},
                 {box({m, m, m}, {m + 6, m + 6, m + 6}), cut({m + 3, m + 3, m + 3}, {m + 6, m + 6, m + 6})}});
  out.push_back({"chopped-even",
                 "Chopped corner, even (Fig. 3-8): 8x8x8 block minus a 4x4x4 corner",
                 {8 + 2 * m, 8 + 2 * m, 8 + 2 * m},
                 {box({m, m, m}, {m + 8, m + 8, m + 8}), cut({m + 4, m + 4, m + 4}, {m + 8, m + 8, m + 8})}});
  return out;
}

}  // namespace pillow
