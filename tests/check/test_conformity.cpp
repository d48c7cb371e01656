// check/conformity.hpp: claims C1 and C2 pass refined meshes and fail meshes
// broken on purpose, naming the element or facet.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "common/check/conformity.hpp"
#include "common/kernel/two_refinement.hpp"
#include "support/check_fixtures.hpp"

using namespace pillow;
using namespace pillow_test;
namespace {
RefinementResult<3> small_refinement() {
  static const StructuredGrid<3> grid({6, 6, 6});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({2, 2, 2}, {4, 4, 4}, true);
  return two_refine(grid, z, RefinementOptions{});
}
}  // namespace

TEST_CASE("a refined mesh is all-hex and conformal") {
  const auto r = small_refinement();
  CHECK(check::all_cubes(r.mesh).ok);
  const auto c = check::conformal(r.mesh);
  CHECK(c.ok);
  CHECK(c.first.empty());
}

TEST_CASE("a detached node is reported as a facet without neighbour") {
  auto r = small_refinement();
  Mesh<3>& m = r.mesh;
  const ElementId e = m.elements_of_cell(m.grid().cell_id({3, 3, 3})).front();
  const NodeId n = m.element(e)[0];
  const NodeId copy = m.add_node(m.param(n));
  m.replace_node(e, n, copy);
  const auto c = check::conformal(m);
  CHECK_FALSE(c.ok);
  CHECK(c.first.find("no neighbour") != std::string::npos);
}

TEST_CASE("a mirrored element is reported as an orientation clash") {
  auto r = small_refinement();
  Mesh<3>& m = r.mesh;
  const ElementId e = m.elements_of_cell(m.grid().cell_id({1, 1, 1})).front();
  // Swap corners c and c ^ 1 for every c: the same node sets, mirrored in x.
  for (int c = 0; c < 8; c += 2) {
    const NodeId a = m.element(e)[c], b = m.element(e)[c + 1], t = m.add_node(m.param(a));
    m.replace_node(e, a, t);
    m.replace_node(e, b, a);
    m.replace_node(e, t, b);
  }
  const auto c = check::conformal(m);
  CHECK_FALSE(c.ok);
  CHECK(c.first.find("orientation") != std::string::npos);
}

TEST_CASE("a repeated node is not a hex") {
  auto r = small_refinement();
  Mesh<3>& m = r.mesh;
  const ElementId e = 0;
  m.replace_node(e, m.element(e)[1], m.element(e)[0]);
  const auto c = check::all_cubes(m);
  CHECK_FALSE(c.ok);
  CHECK(c.first == "element 0 repeats a node");
}

TEST_CASE("C2 and C5 in 2D: a mirrored quad clashes in orientation and has negative corners") {
  const StructuredGrid<2> g({5, 5});
  UniformRefinementZone<2> z(g.extents());
  z.set_box({1, 1}, {3, 3}, true);
  auto r = two_refine(g, z, RefinementOptions{});
  REQUIRE(check::conformal(r.mesh).ok);
  // Mirror the element of cell (0,0) across its own axis 0 by swapping the
  // nodes of its two facets normal to axis 0: same node set, reversed order.
  const ElementId e = r.mesh.elements_of_cell(g.cell_id({0, 0})).front();
  auto v = r.mesh.element(e);
  std::array<NodeId, Cube<2>::corners> temp{};
  for (int k = 0; k < Cube<2>::corners; ++k) {  // detach through temporary nodes, then re-attach mirrored
    temp[k] = r.mesh.add_node(r.mesh.param(v[k]));
    r.mesh.replace_node(e, v[k], temp[k]);
  }
  for (int k = 0; k < Cube<2>::corners; ++k) r.mesh.replace_node(e, temp[k], v[Cube<2>::neighbour(k, 0)]);
  CHECK(mentions(check::conformal(r.mesh), "induce the same orientation"));
  CHECK(mentions(check::positive_jacobians(r.mesh), "element " + std::to_string(e)));
}

TEST_CASE("C2 fails on a facet shared by three elements - C4 on an untouched cell that gained an element") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  const ElementId e = r.mesh.elements_of_cell(grid666().cell_id({0, 0, 0})).front();
  r.mesh.add_element(r.mesh.element(e), r.mesh.info(e));  // the same hex twice
  const auto c2 = check::conformal(r.mesh);
  // Interior facets are now shared by three elements, boundary facets by two
  // of the same orientation; the first one in sorted order is reported.
  CHECK((mentions(c2, "is shared by 3 elements") || mentions(c2, "induce the same orientation")));
  CHECK(c2.violations >= 6);
  CHECK(mentions(check::element_counts(r, z), "cell (0,0,0) was never in a shrink set but holds 2 elements"));
}

// Issue 14: C1 sees geometry. A node moved onto its neighbour along an edge
// keeps every node id distinct, but the edge collapses: C1 fails, naming
// the element and its cell, and `pillowref check` on the mesh as written
// (check_refinement) sees the coincident nodes too.
TEST_CASE("C1 fails on a collapsed edge that keeps every node id distinct") {
  auto r = small_refinement();
  Mesh<3>& m = r.mesh;
  const ElementId e = m.elements_of_cell(m.grid().cell_id({3, 3, 3})).front();
  const auto v = m.element(e);
  m.place(v[1], m.param(v[0]) + Point<3>(1e-9, 0, 0));
  const auto c1 = check::all_cubes(m);
  CHECK_FALSE(c1.ok);
  CHECK(c1.first.find("collapsed") != std::string::npos);
  CHECK(c1.first.find("cell (") != std::string::npos);
  UniformRefinementZone<3> z(m.grid().extents());
  z.set_box({2, 2, 2}, {4, 4, 4}, true);
  const auto ext = check::check_refinement(m, z);
  CHECK(ext.count(check::ViolationKind::CoincidentNodes) >= 1);
  CHECK_FALSE(check::external_check_claim(ext).ok);
  CHECK(check::external_check_claim(ext).first.find("coincident_nodes") == 0);
  // Half the cell's edge is sound, 2^-17 of it is a collapse.
  auto fine = small_refinement();
  CHECK(check::all_cubes(fine.mesh).ok);
  CHECK(check::external_check_claim(check::check_refinement(fine.mesh, z)).ok);
}
