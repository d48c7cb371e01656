#pragma once
/// @file pillow.inl
/// Body of pillow() (pillow.hpp).

#include "pillow.hpp"

namespace pillow {

template <int D>
PillowResult pillow(Mesh<D>& mesh, const ShrinkSet& s, int pass, const PlacementOptions& placement) {
  PillowResult out;

  // Nodes of F with their cones (surface_cones.hpp), and the structured step
  // of each duplicate (node_placement.hpp).
  const SurfaceCones<D> cones = surface_cones(mesh, s.surface);
  const std::vector<NodeId>& nodes = cones.nodes;
  auto slot = [&](NodeId n) { return cones.slot(n); };
  const std::vector<unsigned> cell_fixed = cell_fixed_axes(mesh, s.elements, cones);
  const std::vector<Point<D>> steps = structured_steps(mesh, s.elements, s.surface, cones, cell_fixed);
  std::vector<Duplicate<D>> dups(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    dups[i].original = nodes[i];
    dups[i].step = steps[i];
    dups[i].rho = placement.rho;
    // The quality search keeps the grid planes the structured step kept.
    unsigned kept = 0;
    for (int a = 0; a < D; ++a)
      if ((cell_fixed[i] >> a & 1) && steps[i][a] == 0) kept |= 1u << a;
    dups[i].free_axes = cones.free_axes[i] & ~kept;
  }

  // Record F's original facet nodes before S takes the duplicates.
  std::vector<typename Mesh<D>::FacetNodes> original_faces;
  original_faces.reserve(s.surface.size());
  for (const Facet& f : s.surface) original_faces.push_back(mesh.facet_nodes(f.element, f.facet));

  for (auto& dp : dups) dp.copy = mesh.add_node(mesh.param(dp.original));
  out.duplicated_nodes = static_cast<int>(dups.size());

  for (ElementId e : s.elements) {
    const auto v = mesh.element(e);
    for (NodeId n : v)
      if (const int i = slot(n); i >= 0) mesh.replace_node(e, n, dups[i].copy);
    if (mesh.info(e).shrink_pass < 0) mesh.info(e).shrink_pass = static_cast<std::int8_t>(pass);
  }

  for (std::size_t k = 0; k < s.surface.size(); ++k) {
    const Facet& f = s.surface[k];
    const int a = Cube<D>::facet_axis(f.facet), side = Cube<D>::facet_side(f.facet);
    typename Mesh<D>::Corners corners{};
    for (int c = 0; c < Cube<D>::corners; ++c) {
      const int on_face = (c & ~(1 << a)) | (side << a);
      const NodeId orig = original_faces[k][Cube<D>::position_in_facet(f.facet, on_face)];
      corners[c] = Cube<D>::coordinate(c, a) == side ? orig : dups[slot(orig)].copy;
    }
    ElementInfo info = mesh.info(f.element);
    info.created_pass = static_cast<std::int8_t>(pass + 1);
    info.sheet_mask = static_cast<std::uint8_t>(info.sheet_mask & ~(1u << a));
    info.shrink_pass = static_cast<std::int8_t>(pass);
    out.new_elements.push_back(mesh.add_element(corners, info));
  }

  std::vector<ElementId> affected;  // sorted, unique; local to the pillow
  for (const auto& dp : dups)
    for (ElementId e : mesh.elements_of_node(dp.copy)) affected.push_back(e);
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  out.invalid_elements = place_duplicates(mesh, dups, affected, placement);
  return out;
}

}  // namespace pillow
