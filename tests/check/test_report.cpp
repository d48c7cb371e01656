// check/report.hpp: one name per claim, a report that keeps its first
// violation, numbers in messages.
#include <doctest/doctest.h>

#include <set>

#include "common/check/report.hpp"

using namespace pillow;
using check::Claim;

TEST_CASE("claims: one distinct name each, the register's ids first") {
  std::set<std::string> names;
  for (Claim c : {Claim::AllCubes, Claim::Conformal, Claim::PairingRule, Claim::ElementCounts, Claim::PositiveJacobians, Claim::GeometryPreserved,
                  Claim::Deterministic, Claim::SmoothingKeptDomainAndQuality, Claim::PositiveJacobiansAfterSmoothing, Claim::InputGridOriented,
                  Claim::ExternalCheck, Claim::NestedElementCounts})
    names.insert(std::string(check::claim_name(c)));
  CHECK(names.size() == 12);
  CHECK(check::claim_name(Claim::Conformal) == "C2-conformal");
  CHECK(check::claim_name(Claim::SmoothingKeptDomainAndQuality).substr(0, 3) == "S1-");
}

TEST_CASE("a report keeps its first violation and counts them all") {
  check::Report r;
  CHECK(r.ok);
  r.fail("first");
  r.fail("second");
  CHECK_FALSE(r.ok);
  CHECK(r.first == "first");
  CHECK(r.violations == 2);
  CHECK(check::number(1.0 / 3) == "0.3333333333");
  CHECK(check::number(1e-20) == "1e-20");
  CHECK(check::cell_name(StructuredGrid<3>({4, 4, 4}), 21) == "cell (1,1,1)");
}
