// check/determinism.hpp: claim C7 notices one node placed differently.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("C7 notices a single node placed differently") {
  const auto z = zone666();
  const auto a = two_refine(grid666(), z, RefinementOptions{});
  auto b = two_refine(grid666(), z, RefinementOptions{});
  CHECK(check::same_mesh(a.mesh, b.mesh).ok);
  const NodeId n = b.mesh.node_count() - 1;
  b.mesh.place(n, b.mesh.param(n) + Point<3>(1e-12, 0, 0));
  const auto rep = check::same_mesh(a.mesh, b.mesh);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "node " + std::to_string(n)));
}
