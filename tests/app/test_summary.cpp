// app/summary.hpp: the summary in Table 3-1's terms. The 2x2x2 cube of
// SPEC §2 with Alternative D: 64 replacing elements, an increase of 264
// (the thesis's and SPEC's number, not this program's output).
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "common/app/summary.hpp"

using namespace pillow;

TEST_CASE("summary of the simple cube: SPEC §2's counts, histogram and table") {
  const StructuredGrid<3> grid({12, 12, 12});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({4, 4, 4}, {6, 6, 6}, true);
  const Summary s = summarize(two_refine(grid, z, RefinementOptions{}), z, Alternative::D);
  CHECK(s.urz_cells == 8);
  CHECK(s.urz_elements == 64);
  CHECK(s.tz_increase == 264);
  std::int64_t cells = 0, elements = 0;
  for (const auto& [n, c] : s.tz_histogram) cells += c, elements += n * c;
  CHECK(cells == s.tz_cells);
  CHECK(elements - cells == s.tz_increase);
  CHECK(s.conformal);
  CHECK(s.nonpositive_corners == 0);
  const std::string table = to_table(s);
  CHECK(table.find("tz_increase             264") != std::string::npos);
  CHECK(to_json(s)["tz_increase"] == 264);
}
