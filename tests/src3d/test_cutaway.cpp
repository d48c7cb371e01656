// src3d/cutaway.hpp: the cut-away of a single cube shows exactly the three faces
// that face the camera (the others are culled); a cut keeps elements by centroid.
#include <doctest/doctest.h>

#include "src3d/cutaway.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;
namespace {
io::ReadMesh bar(int cells) {  // cells unit hexes along x, internal corner order
  io::ReadMesh m;
  m.dimension = 3;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i <= cells; ++i) m.points.emplace_back(i, k & 1, k >> 1);
  auto node = [&](int i, int j, int k) { return static_cast<std::int64_t>((j + 2 * k) * (cells + 1) + i); };
  for (int i = 0; i < cells; ++i) {
    std::vector<std::int64_t> c(8);
    for (int b = 0; b < 8; ++b) c[b] = node(i + (b & 1), b >> 1 & 1, b >> 2 & 1);
    m.cells.push_back(c);
  }
  return m;
}
}  // namespace

TEST_CASE("cut-away: a cube shows three faces - a cut keeps elements by centroid") {
  const CutawayResult one = cutaway_svg(bar(1), {}, "cube");
  CHECK(one.faces_drawn == 3);
  CHECK(count(one.svg, "<polygon") == 3);
  // Three hexes in a row: the outer surface has 14 faces, 3 + 3 + 1 face the camera
  // (top and side of each, and one end); cut x<1 keeps the first hex only.
  CHECK(cutaway_svg(bar(3), {}, "bar").faces_drawn == 7);
  CutawayOptions cut;
  cut.cut = parse_cut("x<1");
  const CutawayResult first = cutaway_svg(bar(3), cut, "bar");
  CHECK(first.elements_kept == 1);
  CHECK(first.faces_drawn == 3);
  CHECK_THROWS_WITH(parse_cut("q<1"), doctest::Contains("expected AXIS<VALUE"));
  CHECK_THROWS_WITH(parse_cut("x<abc"), doctest::Contains("is not a number"));
}
