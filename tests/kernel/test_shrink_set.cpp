// kernel/shrink_set.hpp: S = R and every element of the pair sharing a node
// with R; the whole-cell footprint; the congruence closure; repairs until F
// is a manifold and saddle-free.
#include <doctest/doctest.h>

#include <algorithm>

#include "common/kernel/shrink_set.hpp"
#include "common/kernel/two_refinement.hpp"
#include "kernel_fixtures.hpp"
#include "src3d/table_3_1_shapes.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("shrink set of one cell in pass X1: the 3x3 neighbourhood in both layers of its pair") {
  const Mesh<3> m = grid_mesh<3>({6, 6, 6});
  UniformRefinementZone<3> z(m.grid().extents());
  z.set({2, 2, 2}, true);
  Marks marks;
  for (auto selection : {ShrinkSetSelection::Element, ShrinkSetSelection::WholeCell}) {
    ShrinkSetOptions opt;
    opt.selection = selection;
    const ShrinkSet s = select_shrink_set(m, z, SlicePair{0, 2, 2}, {m.grid().cell_id({2, 2, 2})}, 0, RefinementRule::B, opt, marks);
    marks.clear();
    CHECK(s.elements.size() == 18);
    CHECK(s.closure == s.elements);
    CHECK(s.repairs.empty());
    CHECK(s.surface.size() == 2 * 9 + 4 * 6);  // the 2 x 3 x 3 block's faces
    for (ElementId e : s.elements) {
      const Index<3> c = m.grid().cell_index(m.info(e).cell);
      CHECK((c[0] >= 2 && c[0] <= 3 && c[1] >= 1 && c[1] <= 3 && c[2] >= 1 && c[2] <= 3));
    }
  }
}

TEST_CASE("shrink sets of the tripod: repaired where needed, and every F pillowed is a manifold without saddles") {
  Shape<3> tripod;
  for (const auto& s : table_3_1_shapes())
    if (s.name == "tripod") tripod = s;
  const StructuredGrid<3> grid(tripod.grid);
  int repaired = 0, pillowed = 0;
  RefinementObserver<3> obs;
  obs.selected = [&](const Mesh<3>& mesh, const ShrinkSet& s, int, RefinementRule) {
    ++pillowed;
    repaired += !s.repairs.empty();
    int added = 0;
    for (const Repair& r : s.repairs) added += r.elements_added;
    if (!s.repairs.empty()) CHECK(added > 0);
    CHECK(std::includes(s.elements.begin(), s.elements.end(), s.closure.begin(), s.closure.end()));
    CHECK(surface_defects(mesh, s.surface, true).empty());
  };
  RefinementOptions opt;
  opt.alternative = Alternative::B;
  two_refine(grid, tripod.zone(), opt, obs);
  CHECK(pillowed == 6);  // two pairs on each axis
  CHECK(repaired > 0);  // SPEC §2: the tripod needs the manifold repair
}
