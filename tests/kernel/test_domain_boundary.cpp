// SPEC §3 "The domain boundary": every Ω_URZ cell becomes exactly 2^D
// elements wherever it lies (domain corners, the one-layer last pair of an
// odd axis, an axis one cell thick), the mesh stays conformal and valid, and
// the domain's volume is unchanged.
#include <doctest/doctest.h>

#include <random>

#include "common/app/summary.hpp"
#include "common/numerics/multilinear.hpp"

using namespace pillow;

namespace {
template <int D>
Summary refine(const Index<D>& ext, const std::vector<std::pair<Index<D>, Index<D>>>& boxes,
               Alternative alt = Alternative::D) {
  const StructuredGrid<D> grid(ext);
  UniformRefinementZone<D> z(ext);
  for (const auto& [lo, hi] : boxes) z.set_box(lo, hi, true);
  RefinementOptions opt;
  opt.alternative = alt;
  return summarize(two_refine(grid, z, opt), z, alt);
}

template <int D>
double total_measure(const Mesh<D>& m) {
  double v = 0;
  for (ElementId e = 0; e < m.element_count(); ++e) v += element_measure<D>(corner_points(m, e));
  return v;
}
}  // namespace

TEST_CASE("a 2x2x2 region in each corner of the grid gives 64 elements") {
  for (int corner = 0; corner < 8; ++corner) {
    Index<3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) {
      lo[d] = (corner >> d & 1) ? 3 : 0;  // an odd grid: the high corner sits in the one-layer last pair
      hi[d] = lo[d] + 2;
    }
    const Summary s = refine<3>({5, 5, 5}, {{lo, hi}});
    CAPTURE(corner);
    CHECK(s.urz_elements == 64);
    CHECK(s.urz_cells_not_refined == 0);
    CHECK(s.conformal);
    CHECK(s.nonpositive_corners == 0);
  }
}

TEST_CASE("the one-layer last pair of an odd axis and an axis one cell thick") {
  const Summary a = refine<3>({5, 4, 4}, {{{4, 0, 0}, {5, 2, 2}}});  // last layer of an odd axis
  CHECK(a.urz_elements == 4 * 8);
  CHECK(a.conformal);
  CHECK(a.nonpositive_corners == 0);
  const Summary b = refine<3>({6, 1, 6}, {{{2, 0, 2}, {4, 1, 4}}});  // axis 2 is one cell thick
  CHECK(b.urz_elements == 4 * 8);
  CHECK(b.urz_cells_not_refined == 0);
  CHECK(b.conformal);
  CHECK(b.nonpositive_corners == 0);
  const Summary c = refine<2>({1, 1}, {{{0, 0}, {1, 1}}});  // the whole domain is one quad
  CHECK(c.urz_elements == 4);
  CHECK(c.elements == 4);
  CHECK(c.conformal);
}

namespace {
/// One random box region of a random grid of dimension D, touching the
/// domain's high boundary on two trials out of three.
template <int D>
void check_random_box(std::mt19937& rng, int trial, Alternative alt) {
  std::uniform_int_distribution<int> ext(1, D == 2 ? 9 : 6);
  Index<D> e{}, lo{}, hi{};
  for (int d = 0; d < D; ++d) e[d] = ext(rng);
  for (int d = 0; d < D; ++d) {
    lo[d] = std::uniform_int_distribution<int>(0, e[d] - 1)(rng);
    hi[d] = trial % 3 ? e[d] : std::uniform_int_distribution<int>(lo[d] + 1, e[d])(rng);
  }
  const StructuredGrid<D> grid(e);
  UniformRefinementZone<D> z(e);
  z.set_box(lo, hi, true);
  RefinementOptions opt;
  opt.alternative = alt;
  const auto r = two_refine(grid, z, opt);
  const Summary s = summarize(r, z, alt);
  std::string region = "grid";
  double volume = 1;
  for (int d = 0; d < D; ++d) {
    region += (d ? "x" : " ") + std::to_string(e[d]);
    volume *= e[d];
  }
  region += " box";
  for (int d = 0; d < D; ++d) region += (d ? "," : " ") + std::to_string(lo[d]) + ":" + std::to_string(hi[d]);
  region += std::string(" alternative ") + to_char(alt);
  CAPTURE(region);
  CHECK(s.urz_cells_not_refined == 0);
  CHECK(s.conformal);
  CHECK(s.nonpositive_corners == 0);
  CHECK(total_measure(r.mesh) == doctest::Approx(volume));
}
}  // namespace

TEST_CASE("random boundary-touching regions: every selected cell becomes 2^D elements, conformal, valid, volume kept") {
  std::mt19937 rng(20261214);
  for (int trial = 0; trial < 40; ++trial) {
    const auto alt = static_cast<Alternative>(trial / 2 % 4);
    if (trial % 2)
      check_random_box<3>(rng, trial, alt);
    else
      check_random_box<2>(rng, trial, alt);
  }
}

TEST_CASE("options: whole-cell shrink sets, one pass axis, pair offset 1 and pass order all keep the claims") {
  const StructuredGrid<3> grid({8, 7, 6});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({2, 1, 0}, {5, 4, 3}, true);
  struct Case {
    const char* name;
    RefinementOptions opt;
    int per_cell;
  };
  std::vector<Case> cases;
  RefinementOptions whole;
  whole.selection = ShrinkSetSelection::WholeCell;
  cases.push_back({"whole-cell", whole, 8});
  RefinementOptions one;
  one.axes = {1};
  cases.push_back({"axis 2 only (1-to-2)", one, 2});
  RefinementOptions offset;
  offset.pair_offset = 1;
  cases.push_back({"pair offset 1", offset, 8});
  RefinementOptions order;
  order.axes = {2, 0, 1};
  cases.push_back({"order 3,1,2", order, 8});
  for (const auto& c : cases) {
    const auto r = two_refine(grid, z, c.opt);
    const Summary s = summarize(r, z, c.opt.alternative);
    CAPTURE(c.name);
    CHECK(s.urz_elements == c.per_cell * z.size());
    CHECK(s.urz_cells_not_refined == 0);
    CHECK(s.conformal);
    CHECK(s.nonpositive_corners == 0);
    CHECK(total_measure(r.mesh) == doctest::Approx(8.0 * 7 * 6));
  }
}

TEST_CASE("three-refinement's one-layer pairs pillow both of their boundary faces normal to the pass axis, no other") {
  const SlicePair layer{0, 0, 1, 1};  // axis 1, layer 0, one layer, width 1
  CHECK(pillow_boundary_face(layer, 4, {0, 0}));
  CHECK(pillow_boundary_face(layer, 4, {0, 1}));
  CHECK_FALSE(pillow_boundary_face(layer, 4, {1, 0}));
  const SlicePair two_ref_end{0, 3, 1, 2};  // two-refinement's odd last layer
  CHECK_FALSE(pillow_boundary_face(two_ref_end, 4, {0, 1}));
}
