// check/pairing_rule.hpp: claim C3 fails on broken shrink sets.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("C3 fails on a shrink set that misses part of R's neighbourhood, or whose F is not a manifold") {
  const auto z = zone666();
  const StructuredGrid<3>& g = grid666();
  std::vector<check::Report> found;
  RefinementObserver<3> obs;
  obs.selected = [&](const Mesh<3>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
    if (pass != 0) return;
    const check::PairingContext ctx{pass, rule, 0, true, true};
    check::Report ok;
    check::pairing_rule(mesh, z, s, ctx, ok);
    CHECK(ok.ok);
    ShrinkSet missing = s;  // drop the last element: a neighbour of R, or R itself
    missing.elements.pop_back();
    check::Report bad;
    check::pairing_rule(mesh, z, missing, ctx, bad);
    found.push_back(bad);
    ShrinkSet shifted = s;  // claim the wrong pair
    shifted.pair.first_layer += 1;
    check::Report misaligned;
    check::pairing_rule(mesh, z, shifted, ctx, misaligned);
    found.push_back(misaligned);
  };
  two_refine(g, z, RefinementOptions{}, obs);
  REQUIRE(found.size() == 2);
  CHECK_FALSE(found[0].ok);
  CHECK_FALSE(found[1].ok);
  CHECK(mentions(found[1], "not an aligned slice pair"));
}

TEST_CASE("C3 fails when the congruence closure misses an element congruence must add") {
  const StructuredGrid<2> g({6, 6});
  UniformRefinementZone<2> z(g.extents());
  z.set_box({2, 2}, {4, 3}, true);
  int tried = 0;
  std::vector<check::Report> found;
  RefinementObserver<2> obs;
  obs.selected = [&](const Mesh<2>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
    if (pass != 1 || s.closure.empty()) return;
    ++tried;
    ShrinkSet broken = s;  // forget the closure's last element (and S's copy of it)
    const ElementId gone = broken.closure.back();
    broken.closure.pop_back();
    broken.elements.erase(std::find(broken.elements.begin(), broken.elements.end(), gone));
    check::Report rep;
    check::pairing_rule(mesh, z, broken, check::PairingContext{pass, rule, 0, true, true}, rep);
    found.push_back(rep);
  };
  two_refine(g, z, RefinementOptions{}, obs);
  REQUIRE(tried > 0);
  for (const auto& rep : found) {
    CHECK_FALSE(rep.ok);
    CHECK((mentions(rep, "not congruent") || mentions(rep, "is in R but not in the shrink set") ||
           mentions(rep, "shares node")));
  }
}
