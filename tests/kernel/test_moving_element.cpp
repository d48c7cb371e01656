// kernel/node_placement.inl's MovingElement: the qualities and the shortest edge a search reads at a trial
// position, from the lengths it keeps of the edges away from the moving corner, are PlacementCorners's from
// scratch, bit for bit, on the uniform grid and on a warped one (where the parametric corners count too).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "common/kernel/mesh.hpp"
#include "common/kernel/node_placement.inl"

using namespace pillow;

namespace {

/// Both not a number, or equal: bit for bit as far as the search's comparisons go.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// The nodes of a 3^D grid, each moved by up to 0.3 of a cell in every coordinate (deterministic).
template <int D>
std::vector<Point<D>> warped_nodes(const Index<D>& extents, std::mt19937& random) {
  Index<D> node_extents;
  std::int64_t count = 1;
  for (int a = 0; a < D; ++a) count *= (node_extents[a] = extents[a] + 1);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Point<D>> nodes;
  for (std::int64_t id = 0; id < count; ++id) {
    const Index<D> i = multi_index(node_extents, id);
    Point<D> x;
    for (int a = 0; a < D; ++a) x[a] = i[a] + jitter(random);
    nodes.push_back(x);
  }
  return nodes;
}

/// Every element and corner of `grid`'s mesh, the corner moved to 20 random points near its node (some of
/// them folding the element), and 0 where a bit differs.
template <int D>
int differences(std::shared_ptr<const StructuredGrid<D>> grid, std::mt19937& random) {
  const Mesh<D> mesh(grid);
  std::uniform_real_distribution<double> offset(-0.6, 0.6);
  int differ = 0, compared = 0;
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    for (int k = 0; k < Cube<D>::corners; ++k) {
      detail::MovingElement<D> moving(mesh, e, k);
      detail::PlacementCorners<D> scratch(mesh, e);
      for (int t = 0; t < 20; ++t) {
        Point<D> p = mesh.param(mesh.element(e)[k]);
        for (int a = 0; a < D; ++a) p[a] = std::clamp(p[a] + offset(random), 0.0, double(grid->extent(a)));
        const Point<D> x = grid->map(p);
        moving.move_to(x, p);
        scratch.x[k] = x;
        scratch.u[k] = p;
        double shortest = std::numeric_limits<double>::infinity();
        for (int d = 0; d < D; ++d) shortest = std::min(shortest, (x - scratch.x[Cube<D>::neighbour(k, d)]).norm());
        differ += !same(moving.shortest_edge(), shortest);
        for (int d = -1; d < D; ++d)
          differ += !same(moving.quality(d), scratch.quality(d < 0 ? k : Cube<D>::neighbour(k, d)));
        differ += !same(moving.centre_quality(), scratch.centre_quality());
        compared += D + 3;
      }
    }
  REQUIRE(compared > 0);
  return differ;
}

template <int D>
void check_both_grids() {
  std::mt19937 random(20261224);
  Index<D> extents;
  extents.fill(3);
  CHECK(differences<D>(std::make_shared<const StructuredGrid<D>>(extents), random) == 0);
  const auto warped = std::make_shared<const StructuredGrid<D>>(extents, warped_nodes<D>(extents, random));
  REQUIRE_FALSE(warped->uniform());
  CHECK(differences<D>(warped, random) == 0);
}

}  // namespace

TEST_CASE("placement's moving elements: the qualities at a trial position are PlacementCorners's, bit for bit") {
  check_both_grids<2>();
  check_both_grids<3>();
}
