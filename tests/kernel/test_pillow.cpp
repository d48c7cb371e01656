// kernel/pillow.hpp: every node of F gets one duplicate that every element
// of S takes; every face of F becomes one element carved from its S element,
// recorded as made by this pass; the mesh stays conformal.
#include <doctest/doctest.h>

#include <set>

#include "common/check/conformity.hpp"
#include "common/kernel/pillow.hpp"
#include "kernel_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("pillow of a 2x2 block: |F| new elements, one duplicate per node of F, S on the duplicates") {
  Mesh<2> m = grid_mesh<2>({4, 4});
  Marks marks;
  ShrinkSet s;
  s.pair = SlicePair{0, 0, 2};
  s.elements = elements_of<2>(m, {{1, 1}, {2, 1}, {1, 2}, {2, 2}}, marks);
  s.surface = pillow_surface(m, s.elements, marks, s.pair);
  REQUIRE(s.surface.size() == 8);
  std::set<NodeId> f_nodes;
  for (const Facet& f : s.surface)
    for (NodeId n : m.facet_nodes(f.element, f.facet)) f_nodes.insert(n);
  const int elements = m.element_count(), nodes = m.node_count();
  const PillowResult r = pillow::pillow(m, s, 1, PlacementOptions{});
  CHECK(m.element_count() == elements + 8);
  CHECK(m.node_count() == nodes + static_cast<int>(f_nodes.size()));
  CHECK(r.new_elements.size() == 8);
  for (ElementId e : s.elements)
    for (NodeId n : m.element(e)) CHECK(f_nodes.count(n) == 0);  // S holds no original node of F any more
  for (std::size_t k = 0; k < r.new_elements.size(); ++k) {
    const ElementInfo& info = m.info(r.new_elements[k]);
    CHECK(info.created_pass == 2);
    CHECK(info.cell == m.info(s.surface[k].element).cell);
    CHECK(((info.sheet_mask >> Cube<2>::facet_axis(s.surface[k].facet)) & 1) == 0);
  }
  CHECK(check::conformal(m).ok);
  CHECK(check::all_cubes(m).ok);
}
