#pragma once
/// @file nested_counts.inl
/// Body of nested_element_counts() (nested_counts.hpp).

#include <cstdint>
#include <string>

#include "nested_counts.hpp"

namespace pillow::check {

template <int D>
Report nested_element_counts(const LeveledMesh<D>& mesh, const std::vector<const UniformRefinementZone<D>*>& zones,
                             const std::vector<const std::vector<char>*>& touched) {
  Report r;
  r.claim = Claim::NestedElementCounts;
  const int L = static_cast<int>(zones.size());
  if (L == 0) return r;
  // count[l][c]: elements of the final mesh descending from cell c of level l+1's grid.
  std::vector<std::vector<std::int64_t>> count(L);
  for (int l = 0; l < L; ++l) count[l].assign(static_cast<std::size_t>(zones[l]->cell_count()), 0);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const int g = std::max(mesh.level[e], 1) - 1;  // the grid level_cell is a cell of
    const Index<D> c = zones[g]->index(mesh.level_cell[e]);
    for (int l = 0; l <= g; ++l) {
      Index<D> a;
      for (int d = 0; d < D; ++d) a[d] = c[d] >> (g - l);
      ++count[l][static_cast<std::size_t>(zones[l]->id(a))];
    }
  }
  // expected[l][c]: the count the rule gives a region cell, -1 where it gives none.
  std::vector<std::vector<std::int64_t>> expected(L);
  for (int l = L - 1; l >= 0; --l) {
    expected[l].assign(static_cast<std::size_t>(zones[l]->cell_count()), -1);
    for (std::int64_t c : zones[l]->cells()) {
      if (l == L - 1) {
        expected[l][static_cast<std::size_t>(c)] = Cube<D>::corners;
        continue;
      }
      std::int64_t sum = 0;
      const Index<D> ci = zones[l]->index(c);
      for (int k = 0; k < Cube<D>::corners && sum >= 0; ++k) {
        Index<D> ch;
        for (int d = 0; d < D; ++d) ch[d] = 2 * ci[d] + Cube<D>::coordinate(k, d);
        const std::int64_t id = zones[l + 1]->id(ch);
        if (zones[l + 1]->contains(id)) {
          const std::int64_t x = expected[l + 1][static_cast<std::size_t>(id)];
          sum = x < 0 ? -1 : sum + x;
        } else {
          sum = (*touched[l + 1])[static_cast<std::size_t>(id)] ? -1 : sum + 1;
        }
      }
      expected[l][static_cast<std::size_t>(c)] = sum;
    }
  }
  for (int l = 0; l < L; ++l)
    for (std::int64_t c : zones[l]->cells()) {
      const std::int64_t want = expected[l][static_cast<std::size_t>(c)];
      const std::int64_t have = count[l][static_cast<std::size_t>(c)];
      if (want >= 0 && have != want) {
        const Index<D> ci = zones[l]->index(c);
        std::string name = "(";
        for (int d = 0; d < D; ++d) name += (d ? "," : "") + std::to_string(ci[d]);
        r.fail("level " + std::to_string(l + 1) + " cell " + name + ") holds " + std::to_string(have) +
               " elements, not " + std::to_string(want));
      }
    }
  return r;
}

}  // namespace pillow::check
