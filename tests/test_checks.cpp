// Each claim check (common/check/) passes a correct refinement and fails one
// broken on purpose, naming the element, facet or cell: none of them is a
// check that cannot fail.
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

TEST_CASE("every claim holds on a correct refinement, and refine_and_check reports all six") {
  const auto z = zone666();
  const auto c = check::refine_and_check(grid666(), z, RefinementOptions{});
  REQUIRE(c.reports.size() == 6);
  for (const auto& r : c.reports) {
    CAPTURE(check::claim_name(r.claim));
    CHECK(r.ok);
  }
  CHECK(c.first_failure() == nullptr);
}

TEST_CASE("C4 fails when a selected cell loses an element, naming the cell") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  UniformRefinementZone<3> wider = z;
  wider.set({1, 2, 2}, true);  // a cell that was not refined now claims to be in Ω_URZ
  const auto rep = check::element_counts(r, wider);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "cell (1,2,2) is in the uniform refinement zone"));
  r.pairs.front().surface_faces += 1;  // the pillow arithmetic no longer adds up
  CHECK(mentions(check::element_counts(r, z), "plus |F| of every pillow"));
}

TEST_CASE("C5 fails on an element with a node pushed through its opposite face") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  const ElementId e = r.mesh.elements_of_cell(grid666().cell_id({0, 0, 0})).front();
  const NodeId n = r.mesh.element(e)[0];
  r.mesh.place(n, Point<3>(1.5, 0.5, 0.5));  // corner 0 pushed past the element's far side
  const auto rep = check::positive_jacobians(r.mesh);
  CHECK_FALSE(rep.ok);
  CHECK(mentions(rep, "element " + std::to_string(e) + " (in cell (0,0,0))"));
}

TEST_CASE("C6 fails when a boundary node leaves the boundary, or a selected cell's element leaves its cell") {
  const auto z = zone666();
  auto r = two_refine(grid666(), z, RefinementOptions{});
  CHECK(check::geometry_preserved(r.mesh, z).ok);
  auto moved = r;
  moved.mesh.place(0, Point<3>(0.1, 0.0, 0.0));  // the domain's corner node slides off the plane x = 0
  const auto rep = check::geometry_preserved(moved.mesh, z);
  CHECK_FALSE(rep.ok);
  CHECK((mentions(rep, "does not lie on a domain boundary plane") || mentions(rep, "the boundary moved")));
  // Shift every node of one Ω_URZ element by a whole cell: its centroid leaves the cell.
  auto shifted = r;
  const ElementId e = shifted.mesh.elements_of_cell(grid666().cell_id({2, 2, 2})).front();
  const auto elements = shifted.mesh.element(e);
  Mesh<3>::Corners moved_corners = elements;
  for (NodeId& n : moved_corners) n = shifted.mesh.add_node(shifted.mesh.param(n) + Point<3>(1.0, 0, 0));
  shifted.mesh.add_element(moved_corners, shifted.mesh.info(e));
  CHECK(mentions(check::geometry_preserved(shifted.mesh, z), "the Ω_URZ cell it descends from"));
}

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

TEST_CASE("region pictures: a 2D region as rows, y upward - a 3D region as z-slices") {
  pillow_test::RegionCase<2> r2;
  r2.extents = {3, 2};
  r2.selected = {1, 0, 0, 0, 0, 1};  // cells (0,0) and (2,1)
  CHECK(pillow_test::picture(r2) == "grid 3x2, uniform nodes, 2 cells selected\n..#\n#..\n");
  pillow_test::RegionCase<3> r3;
  r3.extents = {2, 1, 2};
  r3.selected = {1, 0, 0, 1};  // (0,0,0) and (1,0,1)
  CHECK(pillow_test::picture(r3) == "grid 2x1x2, uniform nodes, 2 cells selected\nz=0  z=1  \n#.   .#   \n");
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

// proofs/jacobian.md, INTERPRETATIONS I16: the counterexample to C5 on a
// graded grid that the first placement (a rho search along the structured
// step) failed; the quality search of node_placement.hpp step 3 keeps it
// valid, and C5 is claimed on every grid again.
TEST_CASE("C5 holds on the graded grid that was the counterexample to the first placement") {
  pillow_test::RegionCase<3> rc;
  rc.extents = {3, 4, 4};
  rc.selected.assign(48, 0);
  for (const Index<3>& c : {Index<3>{1, 3, 0}, Index<3>{2, 0, 0}, Index<3>{0, 2, 2}, Index<3>{0, 0, 3}})
    rc.selected[static_cast<std::size_t>(rc.cell_id(c))] = 1;
  rc.warp = pillow_test::Warp::Graded;
  rc.spacing = {{1.91, 0.815, 0.77}, {1.445, 1.025, 0.695, 1.805}, {0.575, 0.77, 0.575, 1.055}};
  const auto grid = rc.grid();
  RefinementOptions opt;
  opt.alternative = Alternative::B;
  opt.pair_offset = 1;
  const auto c = check::refine_and_check(grid, rc.zone(), opt);
  for (const auto& r : c.reports)
    if (r.claim != check::Claim::PositiveJacobians) CHECK(r.ok);  // every other claim holds
  CHECK(c.reports[4].ok);
}
