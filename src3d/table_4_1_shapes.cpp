/// @file table_4_1_shapes.cpp
/// The Table 4-1 test models (table_4_1_shapes.hpp).

#include "table_4_1_shapes.hpp"

namespace pillow {

std::vector<Shape<3>> table_4_1_shapes() {
  auto box = [](Index<3> lo, Index<3> hi) { return ShapeBox<3>{lo, hi, true}; };
  auto cut = [](Index<3> lo, Index<3> hi) { return ShapeBox<3>{lo, hi, false}; };
  std::vector<Shape<3>> out;
  out.push_back({"test-a",
                 "Test case A (Fig. 4-1, rebuilt): concavities on a corner",
                 {13, 12, 12},
                 {box({2, 2, 2}, {11, 10, 10}), cut({6, 6, 6}, {11, 10, 10}), cut({4, 8, 8}, {6, 10, 10}),
                  cut({9, 4, 8}, {11, 6, 10}), cut({9, 8, 4}, {11, 10, 6})}});
  Shape<3> b{"test-b", "Test case B (Fig. 4-2, rebuilt): concavities all over", {18, 18, 18}, {box({2, 2, 2}, {16, 16, 16})}};
  for (int x : {2, 14})
    for (int y : {2, 14})
      for (int z : {2, 14}) b.boxes.push_back(cut({x, y, z}, {x + 2, y + 2, z + 2}));
  for (int a = 0; a < 3; ++a)
    for (int side : {2, 14}) {
      Index<3> lo{8, 8, 8};
      lo[a] = side;
      b.boxes.push_back(cut(lo, {lo[0] + 2, lo[1] + 2, lo[2] + 2}));
    }
  out.push_back(b);
  return out;
}

}  // namespace pillow
