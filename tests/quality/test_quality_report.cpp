// quality/quality_report.hpp: minimum, mean, maximum and histogram counts.
#include <doctest/doctest.h>

#include "common/quality/quality_report.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("quality report: min, mean, max and histogram counts") {
  std::vector<CornerPoints<3>> elements{cube<3>(), cube<3>()};
  for (int c = 4; c < 8; ++c) elements[1][c][0] += 1.0;  // SJ 1/sqrt(2)
  const QualityReport r = quality_report<3>(elements);
  REQUIRE(r.stats.size() == all_metrics.size());
  const MetricStats& sj = r.stats[0];
  CHECK(sj.metric == Metric::ScaledJacobian);
  CHECK(sj.min == doctest::Approx(1 / std::sqrt(2.0)));
  CHECK(sj.max == doctest::Approx(1));
  CHECK(sj.mean == doctest::Approx((1 + 1 / std::sqrt(2.0)) / 2));
  std::int64_t total = 0, in_07 = 0;
  for (const auto& b : sj.histogram) {
    total += b.elements;
    if (b.from <= 0.7071 && 0.7071 < b.to) in_07 = b.elements;
  }
  CHECK(total == 2);
  CHECK(in_07 == 1);
  CHECK(r.values[0].size() == 2);
}
