// smooth() on a mesh of a window of its grid (smooth.hpp's smooths_on_window(), INTERPRETATIONS I31): the whole
// grid's report, the window's external check after original nodes moved, and the options it refuses.
#include <doctest/doctest.h>

#include <stdexcept>

#include "common/check/external/check_refinement.hpp"
#include "common/kernel/refinement_window.hpp"
#include "common/smooth/smooth.hpp"

using namespace pillow;

namespace smooth_window_tests {

struct Case {
  std::shared_ptr<const StructuredGrid<3>> grid;
  UniformRefinementZone<3> zone;
};

/// The cells of a 26 x 24 x 22 grid whose centres lie within 3.6 cells of (9, 9, 9): a ball, whose smoothing
/// moves original nodes far enough that a check taking them as the original sees cells holding too many elements.
Case ball_in_grid() {
  const Index<3> e{26, 24, 22};
  Case c{std::make_shared<const StructuredGrid<3>>(e), UniformRefinementZone<3>(e)};
  for_each_index(Index<3>{}, e, [&](const Index<3>& k) {
    double r2 = 0;
    for (int d = 0; d < 3; ++d) r2 += (k[d] + 0.5 - 9) * (k[d] + 0.5 - 9);
    if (r2 <= 3.6 * 3.6) c.zone.set(c.grid->cell_id(k), true);
  });
  return c;
}

}  // namespace smooth_window_tests

TEST_CASE("smoothing on a window: the whole grid's report, and the window's external check after originals moved") {
  const smooth_window_tests::Case c = smooth_window_tests::ball_in_grid();
  RefinementResult<3> windowed = two_refine_on_window<3>(c.grid, c.zone, {});
  REQUIRE(!windowed.mesh.window().is_whole(c.grid->extents()));
  RefinementResult<3> whole = two_refine<3>(c.grid, c.zone, {});
  SmoothOptions so;  // optimize, scope all: original nodes move too
  so.method = SmoothMethod::Optimize;
  so.scope = SmoothScope::All;
  REQUIRE(smooths_on_window(so));
  const SmoothReport on_window = smooth(windowed.mesh, so);
  const SmoothReport on_grid = smooth(whole.mesh, so);
  CHECK(on_window.window_held);
  CHECK(on_grid.window_held);
  // The movable nodes beyond the window are counted (the window holds far fewer).
  CHECK(on_window.movable_nodes == on_grid.movable_nodes);
  CHECK(on_window.movable_nodes > windowed.mesh.node_count());
  CHECK(on_window.moved_nodes == on_grid.moved_nodes);
  CHECK(on_window.sweeps == on_grid.sweeps);
  CHECK(on_window.min_scaled_jacobian_after == on_grid.min_scaled_jacobian_after);
  int originals_moved = 0;
  const Mesh<3>& m = windowed.mesh;
  for (NodeId n = 0; n < m.original_node_count(); ++n)
    originals_moved += m.x(n) != c.grid->node(c.grid->node_id(m.window().node_of_local(n)));
  REQUIRE(originals_moved > 0);
  // The external check of the window takes the grid's nodes as the original, not the moved ones.
  const check::MeshCheckReport rep = check::check_refinement(m, c.zone, true, 2);
  CAPTURE(rep.violations.empty() ? std::string() : rep.violations.front().message);
  CHECK(rep.ok());
}

TEST_CASE("smoothing on a window: refused where it would move what lies beyond the window") {
  const smooth_window_tests::Case c = smooth_window_tests::ball_in_grid();
  RefinementResult<3> windowed = two_refine_on_window<3>(c.grid, c.zone, {});
  REQUIRE(!windowed.mesh.window().is_whole(c.grid->extents()));
  SmoothOptions laplace_all;  // its stopping rule sums over every node
  laplace_all.method = SmoothMethod::Laplace;
  laplace_all.scope = SmoothScope::All;
  CHECK(!smooths_on_window(laplace_all));
  CHECK_THROWS_AS(smooth(windowed.mesh, laplace_all), std::logic_error);
  SmoothOptions fixed;
  fixed.method = SmoothMethod::Optimize;
  fixed.fixed_nodes.assign(static_cast<std::size_t>(windowed.mesh.node_count()), 0);
  fixed.fixed_nodes[0] = 1;
  CHECK(!smooths_on_window(fixed));
  CHECK_THROWS_AS(smooth(windowed.mesh, fixed), std::logic_error);
  SmoothOptions laplace_created;
  laplace_created.method = SmoothMethod::Laplace;
  laplace_created.scope = SmoothScope::Created;
  CHECK(smooths_on_window(laplace_created));
  CHECK(smooth(windowed.mesh, laplace_created).window_held);
}
