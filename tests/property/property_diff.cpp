// Property: `pillowref diff` (check/external/refinement_diff.hpp) decides
// from geometry and topology, never from numbering. On random regions of
// random grids (uniform, graded, warped) under every Alternative, a
// refinement compared with a copy of itself whose nodes are permuted, whose
// elements are permuted and whose every element's corners are rotated by a
// random rotation of the square or cube is "identical topology", and both
// pass every check. (Moving nodes is not part of the property: a smoother
// may carry a transition element's centroid into the next cell, which the
// centroid rule then counts there; README "Conformance kit".)
#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "common/check/external/refinement_diff.hpp"
#include "common/kernel/two_refinement.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace property_diff {

/// The rotations of the D-cube as corner maps: new corner c is old corner map[c].
/// A symmetry permutes the axes and flips some; it is a rotation when the
/// permutation's sign times (-1)^flips is +1 (a reflection would invert every element).
template <int D>
std::vector<std::array<int, Cube<D>::corners>> cube_rotations() {
  std::vector<std::array<int, Cube<D>::corners>> out;
  std::array<int, D> perm{};
  std::iota(perm.begin(), perm.end(), 0);
  do {
    int inversions = 0;
    for (int a = 0; a < D; ++a)
      for (int b = a + 1; b < D; ++b) inversions += perm[a] > perm[b];
    for (int flips = 0; flips < (1 << D); ++flips) {
      if ((inversions + __builtin_popcount(static_cast<unsigned>(flips))) % 2) continue;
      std::array<int, Cube<D>::corners> map{};
      for (int c = 0; c < Cube<D>::corners; ++c) {
        int old = 0;
        for (int d = 0; d < D; ++d) old |= (((c >> perm[d]) & 1) ^ ((flips >> d) & 1)) << d;
        map[c] = old;
      }
      out.push_back(map);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

template <int D>
io::ReadMesh as_read(const Mesh<D>& mesh) {
  io::ReadMesh m;
  m.dimension = D;
  for (const Point<D>& p : mesh.points()) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    x.template head<D>() = p;
    m.points.push_back(x);
    m.node_ids.push_back(static_cast<std::int64_t>(m.node_ids.size()));
  }
  for (const auto& e : mesh.elements()) {
    m.cells.emplace_back(e.begin(), e.end());
    m.cell_ids.push_back(static_cast<std::int64_t>(m.cell_ids.size()));
  }
  return m;
}

/// `m` with its nodes and elements permuted and each element's corners rotated, all drawn.
template <int D>
io::ReadMesh renumbered(const io::ReadMesh& m) {
  const auto rotations = cube_rotations<D>();
  const std::size_t n = m.points.size(), e = m.cells.size();
  std::vector<std::int64_t> node_order(n), element_order(e);
  std::iota(node_order.begin(), node_order.end(), 0);
  std::iota(element_order.begin(), element_order.end(), 0);
  const auto seed = *rc::gen::arbitrary<unsigned>().as("renumbering seed");
  std::mt19937 rng(seed);  // the permutations only need to be arbitrary, not portable
  std::shuffle(node_order.begin(), node_order.end(), rng);
  std::shuffle(element_order.begin(), element_order.end(), rng);
  io::ReadMesh r;
  r.dimension = D;
  r.points.resize(n);
  r.node_ids.resize(n);
  std::vector<std::int64_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) {
    new_index[static_cast<std::size_t>(node_order[k])] = static_cast<std::int64_t>(k);
    r.points[k] = m.points[static_cast<std::size_t>(node_order[k])];
    r.node_ids[k] = static_cast<std::int64_t>(k);
  }
  for (std::size_t k = 0; k < e; ++k) {
    const auto& old = m.cells[static_cast<std::size_t>(element_order[k])];
    const auto& rot = rotations[rng() % rotations.size()];
    std::vector<std::int64_t> v(old.size());
    for (int c = 0; c < Cube<D>::corners; ++c) v[c] = new_index[static_cast<std::size_t>(old[rot[c]])];
    r.cells.push_back(v);
    r.cell_ids.push_back(static_cast<std::int64_t>(k));
  }
  return r;
}

template <int D>
void renumbered_and_moved_copy_is_identical(const RegionCase<D>& region) {
  RC_TAG(pillow_test::to_string(region.warp));
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  RC_TAG(std::string(1, to_char(opt.alternative)));
  const auto grid = region.grid();
  const auto zone = region.zone();
  auto r = two_refine(grid, zone, opt);
  const io::ReadMesh reference = as_read(r.mesh);
  const io::ReadMesh theirs = renumbered<D>(as_read(r.mesh));
  const check::OriginalDomain<D> domain = check::original_from_grid<D>(r.mesh.grid(), &zone);
  const check::DiffReport d = check::diff_refinements<D>(theirs, "theirs", reference, "reference", domain, {});
  RC_CLASSIFY(d.cells > 100, "more than 100 cells");
  if (!d.their_check.ok()) RC_FAIL("theirs fails check: " + d.their_check.violations.front().message);
  if (!d.reference_check.ok()) RC_FAIL("the reference fails check: " + d.reference_check.violations.front().message);
  if (!d.identical())
    RC_FAIL(d.verdict() + "; first: " + d.differences.front().name + ", " + std::to_string(d.differences.front().theirs) +
            " and " + std::to_string(d.differences.front().reference) + " elements");
}

}  // namespace property_diff

RC_DOCTEST_PROP("property: 2D diff of a renumbered copy is identical topology", (const RegionCase<2>& r)) {
  property_diff::renumbered_and_moved_copy_is_identical(r);
}
RC_DOCTEST_PROP("property: 3D diff of a renumbered copy is identical topology", (const RegionCase<3>& r)) {
  property_diff::renumbered_and_moved_copy_is_identical(r);
}
