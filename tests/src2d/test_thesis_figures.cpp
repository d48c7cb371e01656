// The thesis's 2D figures 1-3, 1-4, 1-5 refined with Alternative D. The
// expected counts were derived by hand from SPEC §1 (pillow each column pair's
// rectangle, then each row pair's), in proofs/counting.md, §"Worked 2D
// examples"; they are not outputs of this program.
#include <doctest/doctest.h>

#include "common/app/summary.hpp"
#include "src2d/thesis_figures.hpp"

using namespace pillow;

namespace {
Summary summary_of(const std::string& name) {
  for (const auto& s : thesis_figures_2d())
    if (s.name == name) {
      const StructuredGrid<2> grid(s.grid);
      const auto zone = s.zone();
      return summarize(two_refine(grid, zone, RefinementOptions{}), zone, Alternative::D);
    }
  FAIL("no shape " << name);
  return {};
}
}  // namespace

TEST_CASE("Fig. 1-3: a 2x2 region") {
  const Summary s = summary_of("fig-1-3");
  CHECK(s.urz_elements == 16);
  CHECK(s.elements == 92);
  CHECK(s.tz_cells == 8);
  CHECK(s.tz_histogram == std::map<int, std::int64_t>{{3, 8}});
  CHECK(s.tz_increase == 16);
  CHECK(s.new_elements_per_pass == std::vector<int>{12, 16});
  CHECK(s.conformal);
  CHECK(s.nonpositive_corners == 0);
}

TEST_CASE("Fig. 1-4: a 1x1 region - two cells become 5 (thesis §2.2 'heavy' transition)") {
  const Summary s = summary_of("fig-1-4");
  CHECK(s.urz_elements == 4);
  CHECK(s.elements == 86);
  CHECK(s.tz_cells == 7);
  CHECK(s.tz_histogram == std::map<int, std::int64_t>{{3, 4}, {4, 1}, {5, 2}});
  CHECK(s.tz_increase == 19);
  CHECK(s.new_elements_per_pass == std::vector<int>{10, 12});
  CHECK(s.conformal);
  CHECK(s.nonpositive_corners == 0);
}

TEST_CASE("Fig. 1-5: a 2x1 region uses 8 transition cells, as many as the 2x2 (thesis §1.3.1)") {
  const Summary s = summary_of("fig-1-5");
  CHECK(s.urz_elements == 8);
  CHECK(s.elements == 90);
  CHECK(s.tz_cells == 8);
  CHECK(s.tz_histogram == std::map<int, std::int64_t>{{3, 6}, {5, 2}});
  CHECK(s.tz_increase == 20);
  CHECK(s.new_elements_per_pass == std::vector<int>{10, 16});
  CHECK(s.conformal);
  CHECK(s.nonpositive_corners == 0);
}
