#pragma once
/// @file kernel_fixtures.hpp
/// Small meshes the kernel tests build their shrink sets in.

#include <memory>
#include <vector>

#include "common/kernel/element_marks.hpp"
#include "common/kernel/mesh.hpp"

namespace pillow_test {
using namespace pillow;

/// The uniform grid of `extents` as a mesh, one element per cell (cell id = element id).
template <int D>
Mesh<D> grid_mesh(const Index<D>& extents) {
  return Mesh<D>(std::make_shared<const StructuredGrid<D>>(extents));
}

/// The elements of the given cells, sorted, and their membership marks.
template <int D>
std::vector<ElementId> elements_of(const Mesh<D>& mesh, const std::vector<Index<D>>& cells, Marks& marks) {
  std::vector<ElementId> s;
  for (const auto& c : cells) s.push_back(mesh.elements_of_cell(mesh.grid().cell_id(c)).front());
  std::sort(s.begin(), s.end());
  for (ElementId e : s) marks.insert(e);
  return s;
}

}  // namespace pillow_test
