// check/nested_counts.hpp: C4 across nested levels, on composed levels and on a broken copy.
#include <doctest/doctest.h>

#include "common/check/nested_counts.hpp"
#include "common/kernel/nested_levels.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

TEST_CASE("nested element counts: 16 in a cell selected at both levels, 4 where level 2 left the children alone") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{6, 6});
  UniformRefinementZone<2> z1(grid->extents());
  z1.set_box({0, 0}, {6, 6}, true);
  const RefinementResult<2> r1 = two_refine<2>(grid, z1, RefinementOptions{});
  const LevelGrid<2> lg = level_grid<2>(r1.mesh, z1);
  UniformRefinementZone<2> z2(lg.grid->extents());
  z2.set_box({0, 0}, {4, 4}, true);  // original cells (0,0)..(1,1) whole, at the domain's corner
  const RefinementResult<2> r2 = two_refine<2>(lg.grid, z2, RefinementOptions{});
  LeveledMesh<2> m = compose_levels<2>({{&r1.mesh, &z1, &r1.ever_in_shrink_set, nullptr},
                                        {&r2.mesh, &z2, &r2.ever_in_shrink_set, &lg.coarse_node}});
  std::vector<char> touched1(static_cast<std::size_t>(grid->cell_count()), 1), touched2(lg.grid->cell_count(), 0);
  for (std::int64_t c = 0; c < lg.grid->cell_count(); ++c)
    touched2[c] = touched_cell<2>(r2.mesh, r2.ever_in_shrink_set, c);
  const check::Report ok = check::nested_element_counts<2>(m, {&z1, &z2}, {&touched1, &touched2});
  CHECK_MESSAGE(ok.ok, ok.first);
  CHECK(ok.claim == check::Claim::NestedElementCounts);
  // By hand: original cell (0,0) holds 4 x 4 elements.
  int in00 = 0, in55 = 0;
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    in00 += m.original_cell[e] == grid->cell_id({0, 0});
    in55 += m.original_cell[e] == grid->cell_id({5, 5});
  }
  CHECK(in00 == 16);
  CHECK(in55 == 4);
  // One element fewer in cell (5,5) (a uniform cell of level 1 only): named.
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (m.original_cell[e] == grid->cell_id({5, 5})) {
      m.elements.erase(m.elements.begin() + static_cast<long>(e));
      m.level.erase(m.level.begin() + static_cast<long>(e));
      m.original_cell.erase(m.original_cell.begin() + static_cast<long>(e));
      m.level_cell.erase(m.level_cell.begin() + static_cast<long>(e));
      m.created_pass.erase(m.created_pass.begin() + static_cast<long>(e));
      break;
    }
  const check::Report bad = check::nested_element_counts<2>(m, {&z1, &z2}, {&touched1, &touched2});
  CHECK_FALSE(bad.ok);
  CHECK(bad.first == "level 1 cell (5,5) holds 3 elements, not 4");
}
