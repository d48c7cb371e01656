// kernel/nested_levels.hpp: the next level's grid, the nesting condition and
// its margin (measured here), composing the levels.
#include <doctest/doctest.h>

#include <cstdint>

#include "common/app/adapt_command.hpp"
#include "common/check/external/check_refinement.hpp"
#include "common/kernel/nested_levels.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

namespace nested_levels_test {

/// splitmix64: platform-independent draws for the measured cases.
struct Draw {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  double unit() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
};

/// Farthest (Chebyshev, in fine cells) a cell that level 2's passes touched lies from level 2's region.
template <int D>
int transition_reach(const RefinementResult<D>& r, const UniformRefinementZone<D>& region) {
  const StructuredGrid<D>& g = r.mesh.grid();
  const std::vector<std::int64_t> cells = region.cells();
  int reach = 0;
  for (std::int64_t c = 0; c < g.cell_count(); ++c) {
    if (!touched_cell<D>(r.mesh, r.ever_in_shrink_set, c) || region.contains(c)) continue;
    const Index<D> ci = g.cell_index(c);
    int nearest = 1 << 20;
    for (std::int64_t s : cells) {
      const Index<D> si = region.index(s);
      int m = 0;
      for (int d = 0; d < D; ++d) m = std::max(m, std::abs(si[d] - ci[d]));
      nearest = std::min(nearest, m);
    }
    reach = std::max(reach, nearest);
  }
  return reach;
}

/// The farthest reach over `trials` random selections of an n^D grid, each cell selected at
/// `density` (a transition zone's reach depends on the passes, not on the level they run at).
template <int D>
int measured_reach(int n, int trials, Alternative alt, double density, std::uint64_t seed) {
  Draw draw{seed};
  int worst = 0;
  for (int t = 0; t < trials; ++t) {
    Index<D> ext;
    for (int d = 0; d < D; ++d) ext[d] = n;
    const auto grid = std::make_shared<const StructuredGrid<D>>(ext);
    UniformRefinementZone<D> z(ext);
    for (std::int64_t c = 0; c < z.cell_count(); ++c)
      if (draw.unit() < density) z.set(c, true);
    if (z.empty()) continue;
    RefinementOptions opt;
    opt.alternative = alt;
    worst = std::max(worst, transition_reach(two_refine<D>(grid, z, opt), z));
  }
  return worst;
}

}  // namespace nested_levels_test

using nested_levels_test::measured_reach;

TEST_CASE("level_grid: a two-refined box's uniform elements are the cells of a grid twice as fine") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{4, 4});
  UniformRefinementZone<2> z(grid->extents());
  z.set_box({1, 1}, {3, 3}, true);
  const RefinementResult<2> r = two_refine<2>(grid, z, RefinementOptions{});
  const LevelGrid<2> lg = level_grid<2>(r.mesh, z);
  CHECK(lg.grid->extents() == Index<2>{8, 8});
  int mapped = 0;
  for (std::int64_t k = 0; k < lg.grid->node_count(); ++k) {
    const NodeId n = lg.coarse_node[static_cast<std::size_t>(k)];
    const Point<2> p = lg.grid->node_index_to_param(k);
    if (n == -1) {  // a placeholder: on the domain's boundary, the coarse map at half the index
      if (p.x() == 0 || p.y() == 0 || p.x() == 8 || p.y() == 8)
        CHECK((lg.grid->node(k) - grid->map(p / 2)).norm() == doctest::Approx(0));
      continue;
    }
    ++mapped;
    CHECK(lg.grid->node(k) == r.mesh.x(n));
  }
  CHECK(mapped == 5 * 5);  // the closure of 2x2 cells, twice as fine
  for (std::int64_t c = 0; c < lg.grid->cell_count(); ++c) CHECK(nonpositive_corners<2>(grid_cell_corners(*lg.grid, c)) == 0);
  // Every element of a zone cell is a cell of the fine grid, with its corners in order.
  for (std::int64_t c : z.cells()) CHECK(r.mesh.elements_of_cell(c).size() == 4);
}

TEST_CASE("level_grid: placeholder cells at the zone's concave corners stay positive (a ball, three levels)") {
  // Found on a 32^3 ball over three levels: with placeholder nodes at the
  // coarse map, cells with 7 corners on level 2's zone and one off it were
  // inverted (5 of them here, in 12^3, when the placeholders do not follow).
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{12, 12, 12});
  geometry::Solid ball;
  ball.add(geometry::Sphere{{6, 6, 6}, 3.7});
  const int margin = nesting_margin<3>(Alternative::D);
  const std::vector<int> widen = app::adapt_widening(3, margin);
  const UniformRefinementZone<3> z1 = app::dilated<3>(app::surface_cells<3>(*grid, ball, nullptr), widen[0]);
  const RefinementResult<3> r1 = two_refine<3>(grid, z1, RefinementOptions{});
  const LevelGrid<3> lg2 = level_grid<3>(r1.mesh, z1);
  const UniformRefinementZone<3> ch = children(z1);
  const UniformRefinementZone<3> wide = app::dilated<3>(app::surface_cells<3>(*lg2.grid, ball, &ch), widen[1]);
  UniformRefinementZone<3> z2(wide.extents());
  for (std::int64_t c : wide.cells())
    if (nests<3>(z1, wide.index(c), margin)) z2.set(c, true);
  const RefinementResult<3> r2 = two_refine<3>(lg2.grid, z2, RefinementOptions{});
  const LevelGrid<3> lg3 = level_grid<3>(r2.mesh, z2);
  int inverted = 0;
  for (std::int64_t c = 0; c < lg3.grid->cell_count(); ++c)
    inverted += nonpositive_corners<3>(grid_cell_corners(*lg3.grid, c)) > 0;
  CHECK(inverted == 0);
}

TEST_CASE("children and the nesting condition, with the domain's boundary not an outside") {
  UniformRefinementZone<2> coarse({6, 6});
  coarse.set_box({1, 1}, {5, 5}, true);  // children: fine cells 2..9
  const UniformRefinementZone<2> ch = children(coarse);
  CHECK(ch.size() == 64);
  CHECK(ch.contains(Index<2>{2, 9}));
  CHECK_FALSE(ch.contains(Index<2>{1, 5}));
  CHECK(nests<2>(coarse, {5, 5}, 3));      // 3 from fine cell 2, the zone's first
  CHECK_FALSE(nests<2>(coarse, {4, 5}, 3));  // fine cell 1 is outside, 3 away
  CHECK(nests<2>(coarse, {4, 5}, 2));
  UniformRefinementZone<2> fine(ch.extents());
  fine.set_box({5, 5}, {7, 7}, true);
  CHECK_FALSE(nesting_violation<2>(coarse, fine, 3));
  fine.set(Index<2>{4, 6}, true);
  REQUIRE(nesting_violation<2>(coarse, fine, 3));
  CHECK(*nesting_violation<2>(coarse, fine, 3) == Index<2>{4, 6});
  UniformRefinementZone<2> whole({3, 3});
  whole.set_box({0, 0}, {3, 3}, true);
  CHECK(nests<2>(whole, {0, 0}, 5));  // the domain's boundary is no outside cell
  CHECK_THROWS_AS(nesting_violation<2>(whole, fine, 3), std::invalid_argument);
}

TEST_CASE("nesting margin: the farthest transition zones measured, one cell inside it (2D)") {
  // Sparse random cells make the farthest-reaching transition zones; the
  // margin is the farthest reach plus one (nested_levels.hpp), with a cell to
  // spare in 2D under A, B and D.
  for (Alternative a : {Alternative::A, Alternative::B, Alternative::C, Alternative::D}) {
    CAPTURE(to_char(a));
    const int reach = measured_reach<2>(12, 60, a, 0.03, 11);
    CHECK(reach <= nesting_margin<2>(a) - 1);
    CHECK(reach == (a == Alternative::C ? 2 : 1));
  }
}

TEST_CASE("nesting margin: the farthest transition zones measured, one cell inside it (3D)") {
  // Under C and D the margin is tight: a smaller one fails here.
  for (Alternative a : {Alternative::A, Alternative::B, Alternative::C, Alternative::D}) {
    CAPTURE(to_char(a));
    const int reach = measured_reach<3>(8, 40, a, 0.02, 23);
    CHECK(reach <= nesting_margin<3>(a) - 1);
    if (a == Alternative::C || a == Alternative::D) CHECK(reach == nesting_margin<3>(a) - 1);
  }
}

TEST_CASE("compose_levels: level 2 inside level 1's zone, one conformal mesh, the counts adding up") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{6, 6});
  UniformRefinementZone<2> z1(grid->extents());
  z1.set_box({0, 0}, {5, 5}, true);
  const RefinementOptions opt;
  const RefinementResult<2> r1 = two_refine<2>(grid, z1, opt);
  const LevelGrid<2> lg = level_grid<2>(r1.mesh, z1);
  UniformRefinementZone<2> z2(lg.grid->extents());
  z2.set_box({2, 2}, {6, 6}, true);
  REQUIRE_FALSE(nesting_violation<2>(z1, z2, nesting_margin<2>(opt.alternative)));
  const RefinementResult<2> r2 = two_refine<2>(lg.grid, z2, opt);
  const LeveledMesh<2> m = compose_levels<2>({{&r1.mesh, &z1, &r1.ever_in_shrink_set, nullptr},
                                              {&r2.mesh, &z2, &r2.ever_in_shrink_set, &lg.coarse_node}});
  // Level 1's elements outside its zone, level 2's inside it.
  std::int64_t outside = 0, inside = 0;
  for (ElementId e = 0; e < r1.mesh.element_count(); ++e) outside += !z1.contains(r1.mesh.info(e).cell);
  const UniformRefinementZone<2> ch = children(z1);
  for (ElementId e = 0; e < r2.mesh.element_count(); ++e) inside += ch.contains(r2.mesh.info(e).cell);
  CHECK(static_cast<std::int64_t>(m.elements.size()) == outside + inside);
  std::int64_t level2 = 0;
  for (int l : m.level) level2 += l == 2;
  CHECK(level2 > 16 * 4);  // the 16 region cells' 64 elements and a transition zone
  const check::MeshCheckReport rep = check::check_refined_arrays<2>(m.points, m.elements, lg.grid.get(), &z2, 2);
  CHECK_MESSAGE(rep.ok(), (rep.ok() ? std::string() : rep.violations.front().message));
}

TEST_CASE("compose_levels refuses a level that refined outside the coarser zone") {
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{6, 6});
  UniformRefinementZone<2> z1(grid->extents());
  z1.set_box({1, 1}, {5, 5}, true);
  const RefinementResult<2> r1 = two_refine<2>(grid, z1, RefinementOptions{});
  const LevelGrid<2> lg = level_grid<2>(r1.mesh, z1);
  UniformRefinementZone<2> z2(lg.grid->extents());
  z2.set_box({2, 2}, {4, 4}, true);  // on the zone's edge: its transition zone leaves the zone
  REQUIRE(nesting_violation<2>(z1, z2, nesting_margin<2>(Alternative::D)));
  const RefinementResult<2> r2 = two_refine<2>(lg.grid, z2, RefinementOptions{});
  CHECK_THROWS_AS(compose_levels<2>({{&r1.mesh, &z1, &r1.ever_in_shrink_set, nullptr},
                                     {&r2.mesh, &z2, &r2.ever_in_shrink_set, &lg.coarse_node}}),
                  std::logic_error);
}
