// app/nested_refine.hpp: `--level` arguments, the refusals, every claim on every level.
#include <doctest/doctest.h>

#include <sstream>

#include "common/app/nested_refine.hpp"
#include "common/app/refine_command.hpp"
#include "support/scratch_files.hpp"

using namespace pillow;

TEST_CASE("--level arguments: L:SPEC, levels from 2, none skipped") {
  const auto specs = app::parse_level_specs({"2:box:4:8,4:8", "3:sphere:3,3,1", "2:box:1:2,1:2"});
  REQUIRE(specs.size() == 3);
  CHECK(specs[0].level == 2);
  CHECK(specs[1].spec == "sphere:3,3,1");
  CHECK_THROWS_WITH(app::parse_level_specs({"box:4:8,4:8"}), doctest::Contains("the level"));
  CHECK_THROWS_WITH(app::parse_level_specs({"1:box:4:8,4:8"}), doctest::Contains("levels start at 2"));
  CHECK_THROWS_WITH(app::parse_level_specs({"3:box:4:8,4:8"}), doctest::Contains("level 2 has no region"));
  CHECK_THROWS_WITH(app::parse_level_specs({"2"}), doctest::Contains("expected L:SPEC"));
}

TEST_CASE("refine --level: every claim of both levels, the per-level summary, the mesh passing check") {
  const auto dir = pillow_test::fresh_dir("nested-refine");
  app::RefineRequest q;
  q.grid = {8, 8};
  q.select = {"box:1:7,1:7"};
  q.levels = {"2:box:5:11,5:11"};
  q.smooth = SmoothMethod::None;
  q.output = (dir / "n.vtu").string();
  q.summary = (dir / "n.json").string();
  q.quiet = true;
  std::ostringstream out, err;
  CHECK(app::run_refine<2>(q, out, err) == 0);
  CHECK(err.str().empty());
  const std::string json = pillow_test::contents(q.summary);
  CHECK(json.find("\"levels\"") != std::string::npos);
  CHECK(json.find("\"C4-nested-element-counts\"") != std::string::npos);
  CHECK(json.find("\"holds\": false") == std::string::npos);
  CHECK(std::filesystem::exists(q.output));
}

TEST_CASE("refine --level: a region that breaks the nesting condition is refused, naming the level and the cell") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{8, 8});
  UniformRefinementZone<2> z1(grid->extents());
  z1.set_box({1, 1}, {7, 7}, true);
  const app::LevelRegion<2> region = [](int, const StructuredGrid<2>& g, const UniformRefinementZone<2>&) {
    UniformRefinementZone<2> z(g.extents());
    z.set_box({4, 5}, {8, 8}, true);  // fine cell (4,5) is 2 from fine cell 1, outside level 1's zone
    return z;
  };
  SmoothOptions none;
  none.method = SmoothMethod::None;
  CHECK_THROWS_WITH(app::refine_nested<2>(grid, z1, 2, region, RefinementOptions{}, none),
                    doctest::Contains("level 2's region: cell (4,5) is closer than 3 level-2 cells to a cell outside "
                                      "level 1's region"));
  const app::LevelRegion<2> empty = [](int, const StructuredGrid<2>& g, const UniformRefinementZone<2>&) {
    return UniformRefinementZone<2>(g.extents());
  };
  CHECK_THROWS_WITH(app::refine_nested<2>(grid, z1, 2, empty, RefinementOptions{}, none),
                    doctest::Contains("level 2's region is empty"));
  RefinementOptions partial;
  partial.axes = {0};
  CHECK_THROWS_WITH(app::refine_nested<2>(grid, z1, 2, region, partial, none), doctest::Contains("along every axis"));
  CHECK_THROWS_WITH(app::nested_memory_floor<3>({64, 64, 64}, 4), doctest::Contains("level 4's grid would have more than"));
  CHECK(app::nested_memory_floor<2>({8, 8}, 2) > app::nested_memory_floor<2>({8, 8}, 1));
  RefinementOptions three;
  three.refinement = 3;
  CHECK_THROWS_WITH(app::refine_nested<2>(grid, z1, 2, region, three, none), doctest::Contains("two-refinement"));
}

TEST_CASE("three nested levels in 3D with default smoothing: every claim holds, 512 elements in a cell selected thrice") {
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{4, 4, 4});
  UniformRefinementZone<3> z1(grid->extents());
  z1.set_box({0, 0, 0}, {4, 4, 4}, true);
  const app::LevelRegion<3> region = [](int l, const StructuredGrid<3>& g, const UniformRefinementZone<3>&) {
    UniformRefinementZone<3> z(g.extents());
    if (l == 2) z.set_box({0, 0, 0}, {6, 6, 6}, true);  // the domain's corner: nested up to the boundary
    if (l == 3) z.set_box({0, 0, 0}, {4, 4, 4}, true);  // level 2's first 2^3 cells, 8 fine cells inside its 12^3
    return z;
  };
  const app::NestedRefined<3> r = app::refine_nested<3>(grid, z1, 3, region, RefinementOptions{}, SmoothOptions{});
  for (const check::Report& rep : r.summary.claims) CHECK_MESSAGE(rep.ok, check::claim_name(rep.claim), ": ", rep.first);
  CHECK(r.ok);
  REQUIRE(r.summary.levels.size() == 3);
  CHECK(r.summary.levels[2].region_cells == 64);
  int in_corner = 0;
  for (std::size_t e = 0; e < r.mesh.elements.size(); ++e) in_corner += r.mesh.original_cell[e] == 0;
  CHECK(in_corner == 512);  // 8^3: the cell's 2x2x2 children, theirs, and theirs again
}
