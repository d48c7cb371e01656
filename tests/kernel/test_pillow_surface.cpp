// kernel/pillow_surface.hpp: F (the faces of S whose other side is not in S,
// and the domain faces SPEC §3 selects), the manifold condition (ridges in
// two faces of F, one fan of faces at each node) and the saddle condition
// (inward normals of both signs on one axis at a node).
#include <doctest/doctest.h>

#include <algorithm>

#include "common/kernel/pillow_surface.hpp"
#include "kernel_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("F of a 2x2x2 block in a pair: its 24 outer faces, no defect") {
  const Mesh<3> m = grid_mesh<3>({6, 6, 6});
  Marks marks;
  std::vector<Index<3>> cells;
  for (int k = 2; k < 4; ++k)
    for (int j = 2; j < 4; ++j)
      for (int i = 2; i < 4; ++i) cells.push_back({i, j, k});
  const auto s = elements_of<3>(m, cells, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 2, 2});
  CHECK(f.size() == 24);
  CHECK(std::is_sorted(f.begin(), f.end()));
  CHECK(surface_defects(m, f, true).empty());
}

TEST_CASE("F at the domain boundary: faces normal to the pass axis in a full pair only (SPEC §3)") {
  const Mesh<2> m = grid_mesh<2>({3, 3});
  Marks marks;
  const auto s = elements_of<2>(m, {{0, 0}, {1, 0}}, marks);  // the bottom-left corner, pass X1 pair {0, 1}
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 0, 2});
  // Inner faces: x = 2 and y = 1 (2 edges); on the boundary: x = 0 (normal to the pass axis, pillowed) but not y = 0.
  CHECK(f.size() == 4);
  const auto one_layer = pillow_surface(m, s, marks, SlicePair{0, 0, 1});
  CHECK(one_layer.size() == 3);  // a one-layer pair pillows no boundary face
}

TEST_CASE("two cells meeting in an edge: F is not a manifold there") {
  const Mesh<3> m = grid_mesh<3>({4, 4, 4});
  Marks marks;
  const auto s = elements_of<3>(m, {{2, 1, 1}, {2, 2, 2}}, marks);  // share the edge x in [2,3], y = z = 2
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 2, 2});
  const SurfaceDefects d = surface_defects(m, f, false);
  const NodeId a = static_cast<NodeId>(m.grid().node_id({2, 2, 2})), b = static_cast<NodeId>(m.grid().node_id({3, 2, 2}));
  CHECK(std::find(d.manifold.begin(), d.manifold.end(), a) != d.manifold.end());
  CHECK(std::find(d.manifold.begin(), d.manifold.end(), b) != d.manifold.end());
  CHECK(d.saddle.empty());  // not asked for
}

TEST_CASE("a saddle: four cells around a node, two stacked, one beside each, twisted (SPEC §1)") {
  // Around node (3, 2, 2): A = (2,1,1), B = (2,1,2) above A, C = (3,1,1) beside A along x, D = (2,2,2) beside B
  // along y. At the node F's inward normals include both +z (D's bottom) and -z (C's top).
  const Mesh<3> m = grid_mesh<3>({5, 4, 4});
  Marks marks;
  const auto s = elements_of<3>(m, {{2, 1, 1}, {2, 1, 2}, {3, 1, 1}, {2, 2, 2}}, marks);
  const auto f = pillow_surface(m, s, marks, SlicePair{0, 2, 2});
  const NodeId n = static_cast<NodeId>(m.grid().node_id({3, 2, 2}));
  const SurfaceDefects with = surface_defects(m, f, true);
  CHECK(std::find(with.saddle.begin(), with.saddle.end(), n) != with.saddle.end());
  CHECK(std::find(with.manifold.begin(), with.manifold.end(), n) == with.manifold.end());
  CHECK(surface_defects(m, f, false).saddle.empty());
}
