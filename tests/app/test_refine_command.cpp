// app/refine_command.hpp: from a request to the problem and the options;
// every refusal one line naming the option.
#include <doctest/doctest.h>

#include "common/app/refine_command.hpp"

using namespace pillow;
using app::RefineRequest;

TEST_CASE("refine request: the grid and the selection, the options") {
  RefineRequest q;
  q.grid = {8, 8, 8};
  q.select = {"box:2:4,2:4,2:4"};
  q.unselect = {"box:3:4,3:4,3:4"};
  auto [grid, zone] = app::build_problem<3>(q);
  CHECK(grid.cell_count() == 512);
  CHECK(zone.size() == 7);
  q.axes = {3, 1};
  const RefinementOptions o = app::refinement_options<3>(q);
  CHECK(o.axes == std::vector<int>{2, 0});
  CHECK(o.alternative == Alternative::D);
  q.smooth = SmoothMethod::Laplace;
  CHECK(app::smooth_options(q).scope == SmoothScope::Created);
  q.smooth = SmoothMethod::Optimize;
  CHECK(app::smooth_options(q).scope == SmoothScope::All);
  q.smooth_scope = SmoothScope::Created;
  CHECK(app::smooth_options(q).scope == SmoothScope::Created);
}

TEST_CASE("refine request: refusals name what is wrong") {
  RefineRequest none;
  CHECK_THROWS_WITH(app::build_problem<3>(none), doctest::Contains("give --grid"));
  RefineRequest empty;
  empty.grid = {4, 4};
  CHECK_THROWS_WITH(app::build_problem<2>(empty), doctest::Contains("the selection is empty"));
  RefineRequest small;
  small.grid = {4, 4, 4};
  small.shape = "chopped-even";
  CHECK_THROWS_WITH(app::build_problem<3>(small), doctest::Contains("needs a grid of at least"));
  RefineRequest wrong;
  wrong.grid = {4, 4};
  CHECK_THROWS_WITH(app::build_problem<3>(wrong), doctest::Contains("--grid has 2 extents, the mesh is 3D"));
  RefineRequest iterations;
  iterations.smooth_iterations = -1;
  CHECK_THROWS_WITH(app::smooth_options(iterations), doctest::Contains("--smooth-iterations must be between 0 and 100000"));
}
