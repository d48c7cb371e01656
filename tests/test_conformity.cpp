// The conformity check (claims 1 and 2) passes refined meshes and fails
// meshes broken on purpose, naming the element.
#include <doctest/doctest.h>

#include "common/check/conformity.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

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
