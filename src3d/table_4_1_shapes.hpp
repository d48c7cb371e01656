#pragma once
/// @file table_4_1_shapes.hpp
/// The two test models of thesis Ch. 4 (Figs. 4-1 and 4-2, Table 4-1),
/// rebuilt as regions of the same character: the thesis shows them only as
/// pictures (INTERPRETATIONS I25).
///  - test-a, "concavities on a corner": a 9x8x8 block with its corner
///    chopped off (5x4x4) and a 2x2x2 notch along each of the three edges
///    the cut leaves; its two-refinement (Alternative D) adds 6 548 hexes,
///    the thesis's 6 432 within 2 %.
///  - test-b, "concavities all over": a 14x14x14 block with a 2x2x2 notch
///    at each of its 8 corners and a 2x2x2 pocket in the middle of each of
///    its 6 faces; its two-refinement adds 26 656 hexes, the thesis's
///    26 472 within 1 %.

#include <vector>

#include "../common/kernel/shape.hpp"

namespace pillow {

std::vector<Shape<3>> table_4_1_shapes();

}  // namespace pillow
