// app/summary.hpp: the summary in Table 3-1's terms. The 2x2x2 cube of
// SPEC §2 with Alternative D: 64 replacing elements, an increase of 264
// (the thesis's and SPEC's number, not this program's output).
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "common/app/summary.hpp"
#include "common/check/claims.hpp"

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

TEST_CASE("summary from already-checked claims: the same keys, taken from C1 and C2 when given") {
  const StructuredGrid<3> grid({6, 6, 6});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({1, 1, 1}, {4, 3, 3}, true);
  const auto checked = check::refine_and_check<3>(grid, z, RefinementOptions{}, {}, false);
  const Summary own = summarize(checked.result, z, Alternative::D);
  const Summary reused = summarize(checked.result, z, Alternative::D, &checked.reports);
  CHECK(summary_json(own) == summary_json(reused));
  CHECK(reused.conformal);
  // The reports are what it reads: a C2 report that failed makes the summary say so.
  std::vector<check::Report> reports = checked.reports;
  for (check::Report& r : reports)
    if (r.claim == check::Claim::Conformal) r.fail("facet 3 of element 7 has no partner");
  const Summary told = summarize(checked.result, z, Alternative::D, &reports);
  CHECK_FALSE(told.conformal);
  CHECK(told.conformal_first_violation == "facet 3 of element 7 has no partner");
}
