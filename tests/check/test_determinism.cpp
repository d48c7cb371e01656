// check/determinism.hpp: claim C7 notices one node placed differently.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "support/region_case.hpp"

using namespace pillow;
namespace {
const StructuredGrid<3>& grid666() {
  static const StructuredGrid<3> grid({6, 6, 6});
  return grid;
}
UniformRefinementZone<3> zone666() {
  UniformRefinementZone<3> z(grid666().extents());
  z.set_box({2, 2, 2}, {4, 4, 4}, true);
  return z;
}
bool mentions(const check::Report& r, const std::string& what) { return r.first.find(what) != std::string::npos; }
}  // namespace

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
