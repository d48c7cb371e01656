// kernel/cell_window.hpp, kernel/refinement_window.hpp and the windowed Mesh:
// a window's numbering, its sides, which windows hold, the whole grid's arrays
// put back; and the claims and the external check on a windowed refinement,
// with a face on a window side broken on purpose.
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "common/kernel/refinement_window.hpp"

using namespace pillow;

namespace refinement_window_tests {

template <int D>
UniformRefinementZone<D> box_zone(const Index<D>& extents, const Index<D>& lo, const Index<D>& hi) {
  UniformRefinementZone<D> z(extents);
  z.set_box(lo, hi, true);
  return z;
}

}  // namespace refinement_window_tests

TEST_CASE("cell window: its own numbering of cells and nodes, the grid's order restricted") {
  const CellWindow<3> w{{2, 1, 3}, {6, 4, 5}};
  CHECK(w.extents() == Index<3>{4, 3, 2});
  CHECK(w.cell_count() == 24);
  CHECK(w.node_count() == 5 * 4 * 3);
  const StructuredGrid<3> grid({8, 8, 8});
  std::int64_t previous = -1;
  for (std::int64_t k = 0; k < w.cell_count(); ++k) {
    const Index<3> c = w.cell_of_local(k);
    CHECK(w.contains(c));
    CHECK(w.local_cell(c) == k);
    CHECK(grid.cell_id(c) > previous);  // increasing: the grid's order restricted
    previous = grid.cell_id(c);
  }
  previous = -1;
  for (std::int64_t k = 0; k < w.node_count(); ++k) {
    const std::int64_t id = grid.node_id(w.node_of_local(k));
    CHECK(id > previous);
    previous = id;
  }
  CHECK(!w.contains({1, 1, 3}));
  CHECK(!w.contains({2, 1, 5}));
  CHECK(CellWindow<3>::whole({8, 8, 8}).is_whole({8, 8, 8}));
  CHECK(!w.is_whole({8, 8, 8}));
}

TEST_CASE("mesh on a window: the window's cells and nodes, at the grid's parameters") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{10, 7});
  const CellWindow<2> w{{3, 0}, {7, 4}};
  const Mesh<2> m(grid, w);
  CHECK(m.element_count() == 16);
  CHECK(m.node_count() == 25);
  CHECK(m.original_node_count() == 25);
  for (NodeId n = 0; n < m.node_count(); ++n) {
    CHECK(m.param(n) == grid->node_index_to_param(grid->node_id(w.node_of_local(n))));
    CHECK(whole_node(m, n) == grid->node_id(w.node_of_local(n)));
  }
  for (ElementId e = 0; e < m.element_count(); ++e) {
    CHECK(m.info(e).cell == grid->cell_id(w.cell_of_local(e)));
    CHECK(whole_element(m, e) == m.info(e).cell);
    CHECK(m.elements_of_cell(m.info(e).cell) == std::vector<ElementId>{e});
  }
  CHECK(m.elements_of_cell(grid->cell_id({0, 0})).empty());
  CHECK(m.elements_of_cell(grid->cell_id({7, 2})).empty());
  // Cell (3,0): its low facet on axis 1 is a window side inside the grid; its low facet on axis 2 is the grid's side.
  const ElementId corner = static_cast<ElementId>(w.local_cell({3, 0}));
  CHECK(m.on_window_side(corner, Cube<2>::facet(0, 0)));
  CHECK(m.is_window_face(corner, Cube<2>::facet(0, 0)));
  CHECK(!m.on_window_side(corner, Cube<2>::facet(1, 0)));
  CHECK(!m.on_window_side(corner, Cube<2>::facet(0, 1)));
  CHECK(!m.across(corner, Cube<2>::facet(0, 0)));
  const ElementId top = static_cast<ElementId>(w.local_cell({5, 3}));
  CHECK(m.on_window_side(top, Cube<2>::facet(1, 1)));
  // The whole grid's window: no window sides, the same mesh as Mesh(grid).
  const Mesh<2> whole(grid);
  CHECK(whole.window().is_whole(grid->extents()));
  CHECK(!whole.on_window_side(0, Cube<2>::facet(0, 0)));
  const WholeMesh<2> arrays = whole_mesh(whole);
  CHECK(arrays.points == whole.points());
  CHECK(arrays.elements == whole.elements());
}

TEST_CASE("windows to try: growing boxes around the zone, the whole grid last") {
  using refinement_window_tests::box_zone;
  const Index<3> e{100, 40, 30};
  const auto z = box_zone<3>(e, {50, 10, 12}, {53, 12, 14});
  const CellWindow<3> first = window_around(z, kFirstWindowMargin);
  CHECK(first.lo == Index<3>{50 - kFirstWindowMargin, 10 - kFirstWindowMargin, 12 - kFirstWindowMargin});
  CHECK(first.hi == Index<3>{53 + kFirstWindowMargin, 12 + kFirstWindowMargin, 14 + kFirstWindowMargin});
  const auto windows = windows_to_try(z);
  REQUIRE(windows.size() >= 2);
  CHECK(windows.front() == first);
  CHECK(windows.back().is_whole(e));
  for (std::size_t k = 1; k < windows.size(); ++k) {
    CHECK(windows[k] != windows[k - 1]);
    CHECK(windows[k].cell_count() > windows[k - 1].cell_count());
  }
  CHECK(window_around(z, 1000).is_whole(e));
  CHECK_THROWS_AS(window_around(UniformRefinementZone<3>(e), 1), std::invalid_argument);
}

TEST_CASE("window held: a refinement kept clear of the window's sides, or not") {
  using refinement_window_tests::box_zone;
  const Index<3> e{24, 20, 20};
  const auto grid = std::make_shared<const StructuredGrid<3>>(e);
  const auto z = box_zone<3>(e, {10, 8, 8}, {13, 11, 12});
  // The selection's own bounding box: its shrink sets reach every side of it.
  bool refused = false;
  try {
    refused = !window_held(two_refine<3>(grid, z, {}, {}, window_around(z, 0)));
  } catch (const WindowTooSmall&) {
    refused = true;
  }
  CHECK(refused);
  const RefinementResult<3> held = two_refine<3>(grid, z, {}, {}, window_around(z, kFirstWindowMargin));
  CHECK(window_held(held));
  const RefinementResult<3> whole = two_refine<3>(grid, z, {});
  CHECK(held.mesh.element_count() + (grid->cell_count() - held.mesh.window().cell_count()) ==
        whole.mesh.element_count());
  const WholeMesh<3> put_back = whole_mesh(held.mesh);
  CHECK(put_back.points == whole.mesh.points());
  CHECK(put_back.elements == whole.mesh.elements());
  // A selected cell beyond the window is refused.
  CHECK_THROWS_AS(two_refine<3>(grid, z, {}, {}, CellWindow<3>{{0, 0, 0}, {11, 20, 20}}), std::invalid_argument);
}

TEST_CASE("claims on a window: every claim holds, and a window face that is not the grid's fails C2 and C6") {
  using refinement_window_tests::box_zone;
  const Index<3> e{30, 26, 24};
  const auto grid = std::make_shared<const StructuredGrid<3>>(e);
  const auto z = box_zone<3>(e, {12, 10, 9}, {16, 14, 13});
  const check::CheckedRefinement<3> r = check::refine_and_check<3>(grid, z, {}, {}, true, Materialise::Window);
  REQUIRE(!r.result.mesh.window().is_whole(e));
  for (const check::Report& rep : r.reports) {
    CAPTURE(check::claim_name(rep.claim));
    CAPTURE(rep.first);
    CHECK(rep.ok);
  }
  // Break a face on a window side: a corner of an untouched element there becomes a node of its own, at the same
  // place, so that the face is no longer the grid's face that the implicit cell beyond it has.
  RefinementResult<3> broken = two_refine<3>(grid, z, {}, {}, r.result.mesh.window());
  Mesh<3>& m = broken.mesh;
  const ElementId e0 = static_cast<ElementId>(m.window().local_cell(m.window().lo));
  REQUIRE(m.is_window_face(e0, Cube<3>::facet(0, 0)));
  const NodeId old = m.element(e0)[0];
  const NodeId fresh = m.add_node(m.param(old));
  m.replace_node(e0, old, fresh);
  CHECK(!m.is_window_face(e0, Cube<3>::facet(0, 0)));
  const check::Report c2 = check::conformal(m);
  CHECK(!c2.ok);
  CHECK(c2.first.find("has no neighbour and is not on the domain boundary") != std::string::npos);
  CHECK(!check::geometry_preserved(m, z).ok);
}

TEST_CASE("refinement on a window: each window is shown before its refinement starts, and may be refused") {
  using refinement_window_tests::box_zone;
  const Index<3> e{40, 40, 40};
  const auto grid = std::make_shared<const StructuredGrid<3>>(e);
  const auto z = box_zone<3>(e, {18, 18, 18}, {22, 22, 22});
  std::vector<CellWindow<3>> shown;
  const RefinementResult<3> r =
      two_refine_on_window<3>(grid, z, {}, {}, [&](const CellWindow<3>& w) { shown.push_back(w); });
  REQUIRE(shown.size() == 1);
  CHECK(shown.front() == windows_to_try(z).front());
  CHECK(r.mesh.window() == shown.front());
  CHECK_THROWS_WITH(
      two_refine_on_window<3>(grid, z, {}, {}, [](const CellWindow<3>&) { throw std::runtime_error("too much"); }),
      "too much");
}
