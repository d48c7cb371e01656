// app/refine_command.hpp: from a request to the problem and the options;
// every refusal one line naming the option.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "common/app/refine_command.hpp"
#include "support/scratch_files.hpp"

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

namespace refine_window_cases {

/// run_refine<D> of `q` with and without --whole-grid: exit codes, summaries and meshes (as .vtu and, binary, as
/// .vtu again) must be the same bytes.
template <int D>
void same_as_whole_grid(RefineRequest q, const std::string& name) {
  const auto dir = pillow_test::fresh_dir("window-" + name);
  std::string files[2][3];
  int status[2];
  for (int whole = 0; whole < 2; ++whole) {
    q.whole_grid = whole != 0;
    const std::string stem = (dir / (whole ? "whole" : "window")).string();
    for (int binary = 0; binary < 2; ++binary) {
      q.binary = binary != 0;
      q.output = stem + (binary ? "-binary.vtu" : ".vtu");
      q.summary = stem + ".json";
      std::ostringstream out, err;
      status[whole] = app::run_refine<D>(q, out, err);
      INFO(err.str());
      files[whole][binary] = pillow_test::contents(q.output);
      CHECK(!files[whole][binary].empty());
    }
    files[whole][2] = pillow_test::contents(q.summary);
  }
  CAPTURE(name);
  CHECK(status[0] == status[1]);
  CHECK(status[0] == 0);
  CHECK(files[0][0] == files[1][0]);
  CHECK(files[0][1] == files[1][1]);
  CHECK(files[0][2] == files[1][2]);
}

RefineRequest request(std::vector<int> grid, std::vector<std::string> select) {
  RefineRequest q;
  q.grid = std::move(grid);
  q.select = std::move(select);
  q.smooth = SmoothMethod::None;
  q.quiet = true;
  return q;
}

}  // namespace refine_window_cases

TEST_CASE("refine on a window: the same files as --whole-grid") {
  using refine_window_cases::request;
  using refine_window_cases::same_as_whole_grid;
  // A box far from every side of a large grid: the window is a small part of it.
  same_as_whole_grid<3>(request({40, 36, 32}, {"box:17:23,15:19,14:20"}), "box3");
  // Scattered cells: a window around all of them.
  same_as_whole_grid<3>(request({30, 30, 30}, {"box:8:9,8:9,8:9", "box:12:13,20:21,9:10", "box:21:22,10:11,19:20"}),
                        "scattered3");
  // A ball touching the grid's low sides: the window reaches them there.
  same_as_whole_grid<3>(request({32, 28, 28}, {"sphere:0.0,0.0,0.0,6.0"}), "corner3");
  RefineRequest c = request({36, 36, 36}, {"sphere:18.0,18.0,18.0,4.5"});
  c.alternative = Alternative::C;
  same_as_whole_grid<3>(c, "alternative-c");
  RefineRequest three = request({36, 30, 30}, {"box:16:20,14:17,13:17"});
  three.refinement = 3;
  same_as_whole_grid<3>(three, "three-refinement");
  RefineRequest axis = request({30, 30, 30}, {"box:12:17,12:16,13:15"});
  axis.axes = {2};
  axis.pair_offset = 1;
  same_as_whole_grid<3>(axis, "one-axis");
  same_as_whole_grid<2>(request({200, 160}, {"sphere:90.0,70.0,15.0"}), "ball2");
  RefineRequest a = request({120, 120}, {"box:50:52,60:70", "box:70:71,40:41"});
  a.alternative = Alternative::A;
  same_as_whole_grid<2>(a, "alternative-a2");
}

TEST_CASE("refine on a window with smoothing: the same files as --whole-grid") {
  using refine_window_cases::request;
  using refine_window_cases::same_as_whole_grid;
  // The default smoothing (optimize, scope all: original nodes move too).
  RefineRequest optimize = request({24, 22, 20}, {"box:10:13,9:12,8:11"});
  optimize.smooth = SmoothMethod::Optimize;
  same_as_whole_grid<3>(optimize, "optimize3");
  RefineRequest created = request({120, 100}, {"sphere:60.0,50.0,9.0"});
  created.smooth = SmoothMethod::Optimize;
  created.smooth_scope = SmoothScope::Created;
  same_as_whole_grid<2>(created, "optimize-created2");
  RefineRequest laplace = request({100, 90}, {"box:40:50,30:36"});
  laplace.smooth = SmoothMethod::Laplace;
  same_as_whole_grid<2>(laplace, "laplace2");
}

TEST_CASE("refine on a window: the memory limit is the window's without -o, the whole grid's with it") {
  RefineRequest q = refine_window_cases::request({200, 200, 200}, {"box:96:104,96:104,96:104"});
  q.max_memory = "300M";
  const auto dir = pillow_test::fresh_dir("window-memory");
  q.summary = (dir / "box.json").string();
  std::ostringstream out, err;
  CHECK(app::run_refine<3>(q, out, err) == 0);
  // The same box in the middle of a 40^3 grid, the whole grid held, adds as many elements to its grid's cells.
  RefineRequest small = refine_window_cases::request({40, 40, 40}, {"box:16:24,16:24,16:24"});
  small.whole_grid = true;
  small.summary = (dir / "small.json").string();
  CHECK(app::run_refine<3>(small, out, err) == 0);
  const auto added =
      nlohmann::json::parse(pillow_test::contents(small.summary))["elements"].get<std::int64_t>() - 64000;
  CHECK(added > 0);
  CHECK(nlohmann::json::parse(pillow_test::contents(q.summary))["elements"].get<std::int64_t>() == 8000000 + added);
  q.output = (dir / "box.vtu").string();
  q.summary.clear();
  CHECK_THROWS_WITH(app::run_refine<3>(q, out, err),
                    doctest::Contains("refine of 8000000 cells (512 selected) needs about"));
  CHECK(pillow_test::entries(dir) == 2);  // the two summaries only: nothing written, no temporary
}
