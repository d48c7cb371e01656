// check/smoothing.hpp: claim S1 holds on an unchanged mesh and fails when a
// boundary node leaves its plane, an element's centroid leaves its cell, or
// a corner is inverted.
#include <doctest/doctest.h>

#include <memory>

#include "common/check/smoothing.hpp"

using namespace pillow;

TEST_CASE("S1 holds when nothing moved, and fails when smoothing broke the domain or an element") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{3, 3});
  const Mesh<2> original(grid);
  const std::vector<Point<2>> before = original.points();
  CHECK(check::smoothing_preserved(before, original).ok);
  Mesh<2> off = original;  // a node of the side x = 0 moved off the plane
  off.move_physical(static_cast<NodeId>(grid->node_id({0, 1})), Point<2>(0.2, 1));
  const check::Report r1 = check::smoothing_preserved(before, off);
  CHECK_FALSE(r1.ok);
  CHECK(r1.first.find("left its boundary plane on axis 1") != std::string::npos);
  Mesh<2> inverted = original;  // an interior node pushed past its neighbour
  inverted.move_physical(static_cast<NodeId>(grid->node_id({1, 1})), Point<2>(2.4, 1));
  const check::Report r2 = check::smoothing_preserved(before, inverted);
  CHECK_FALSE(r2.ok);
  CHECK(r2.claim == check::Claim::SmoothingKeptDomainAndQuality);
}
