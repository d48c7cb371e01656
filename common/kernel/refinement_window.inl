#pragma once
/// @file refinement_window.inl
/// Bodies of refinement_window.hpp.

#include <algorithm>
#include <stdexcept>

#include "refinement_window.hpp"

namespace pillow {

namespace detail {

/// Ω_URZ's bounding box (one scan of the zone).
template <int D>
CellWindow<D> bounding_box(const UniformRefinementZone<D>& urz) {
  const std::vector<std::int64_t> cells = urz.cells();
  if (cells.empty()) throw std::invalid_argument("a window around an empty selection");
  CellWindow<D> w{urz.index(cells.front()), urz.index(cells.front())};
  for (std::int64_t c : cells) {
    const Index<D> k = urz.index(c);
    for (int d = 0; d < D; ++d) {
      w.lo[d] = std::min(w.lo[d], k[d]);
      w.hi[d] = std::max(w.hi[d], k[d] + 1);
    }
  }
  return w;
}

/// `box` grown by `margin` cells per side, clamped to a grid of `extents`.
template <int D>
CellWindow<D> grown(CellWindow<D> box, int margin, const Index<D>& extents) {
  for (int d = 0; d < D; ++d) {
    box.lo[d] = std::max(0, box.lo[d] - margin);
    box.hi[d] = std::min(extents[d], box.hi[d] + margin);
  }
  return box;
}

}  // namespace detail

template <int D>
CellWindow<D> window_around(const UniformRefinementZone<D>& urz, int margin) {
  return detail::grown<D>(detail::bounding_box<D>(urz), margin, urz.extents());
}

template <int D>
std::vector<CellWindow<D>> windows_to_try(const UniformRefinementZone<D>& urz) {
  std::vector<CellWindow<D>> out;
  const CellWindow<D> box = detail::bounding_box<D>(urz), whole = CellWindow<D>::whole(urz.extents());
  for (int margin = kFirstWindowMargin; out.empty() || out.back() != whole; margin *= 2) {
    const CellWindow<D> w = detail::grown<D>(box, margin, urz.extents());
    if (out.empty() || w != out.back()) out.push_back(w);
  }
  return out;
}

template <int D>
bool window_held(const RefinementResult<D>& r) {
  const Mesh<D>& m = r.mesh;
  const CellWindow<D>& w = m.window();
  const StructuredGrid<D>& grid = m.grid();
  if (w.is_whole(grid.extents())) return true;
  for (std::size_t c = 0; c < r.ever_in_shrink_set.size(); ++c) {
    if (!r.ever_in_shrink_set[c]) continue;
    const Index<D> k = grid.cell_index(static_cast<std::int64_t>(c));
    for (int d = 0; d < D; ++d) {
      if (w.lo[d] > 0 && k[d] - w.lo[d] < kWindowClearance) return false;
      if (w.hi[d] < grid.extent(d) && w.hi[d] - 1 - k[d] < kWindowClearance) return false;
    }
  }
  return true;
}

template <int D>
RefinementResult<D> two_refine_on_window(std::shared_ptr<const StructuredGrid<D>> grid,
                                         const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                         const std::function<RefinementObserver<D>(int)>& observer,
                                         const BeforeWindow<D>& before) {
  const std::vector<CellWindow<D>> windows = windows_to_try(urz);
  for (std::size_t k = 0;; ++k) {
    if (before) before(windows[k]);
    const RefinementObserver<D> obs = observer ? observer(static_cast<int>(k)) : RefinementObserver<D>{};
    if (k + 1 == windows.size()) return two_refine<D>(grid, urz, opt, obs, windows[k]);
    try {
      RefinementResult<D> r = two_refine<D>(grid, urz, opt, obs, windows[k]);
      if (window_held(r)) return r;
    } catch (const WindowTooSmall&) {
    }
  }
}

template <int D>
ElementId whole_element(const Mesh<D>& m, ElementId e) {
  const std::int64_t originals = m.window().cell_count();
  if (e < originals) return static_cast<ElementId>(m.info(e).cell);
  return static_cast<ElementId>(m.grid().cell_count() + (e - originals));
}

template <int D>
NodeId whole_node(const Mesh<D>& m, NodeId n) {
  if (m.is_original_node(n)) return static_cast<NodeId>(m.grid().node_id(m.window().node_of_local(n)));
  return static_cast<NodeId>(m.grid().node_count() + (n - m.original_node_count()));
}

template <int D>
WholeMesh<D> whole_mesh(const Mesh<D>& m) {
  const StructuredGrid<D>& grid = m.grid();
  const CellWindow<D>& w = m.window();
  const std::int64_t cells = grid.cell_count(), originals = w.cell_count();
  const std::int64_t created_nodes = m.node_count() - m.original_node_count();
  WholeMesh<D> out;
  out.points = grid.nodes();
  out.points.reserve(static_cast<std::size_t>(grid.node_count() + created_nodes));
  for (NodeId n = m.original_node_count(); n < m.node_count(); ++n) out.points.push_back(m.x(n));
  std::vector<NodeId> node_of(static_cast<std::size_t>(m.node_count()));
  for (NodeId n = 0; n < m.node_count(); ++n) node_of[static_cast<std::size_t>(n)] = whole_node(m, n);
  // The grid's nodes keep their places in a window: no pillow moves one (node_placement.hpp).
  for (NodeId n = 0; n < m.original_node_count(); ++n)
    out.points[static_cast<std::size_t>(node_of[static_cast<std::size_t>(n)])] = m.x(n);
  const std::int64_t elements = cells + (m.element_count() - originals);
  out.elements.resize(static_cast<std::size_t>(elements));
  out.infos.resize(static_cast<std::size_t>(elements));
  auto put = [&](ElementId e) {
    const auto slot = static_cast<std::size_t>(whole_element(m, e));
    for (int k = 0; k < Cube<D>::corners; ++k)
      out.elements[slot][k] = node_of[static_cast<std::size_t>(m.element(e)[k])];
    out.infos[slot] = m.info(e);
  };
  const Index<D> node_extents = [&] {
    Index<D> e = grid.extents();
    for (int d = 0; d < D; ++d) ++e[d];
    return e;
  }();
  for (std::int64_t c = 0; c < cells; ++c) {
    const Index<D> k = grid.cell_index(c);
    if (w.contains(k)) continue;
    auto& v = out.elements[static_cast<std::size_t>(c)];
    for (int i = 0; i < Cube<D>::corners; ++i) {
      Index<D> n = k;
      for (int d = 0; d < D; ++d) n[d] += Cube<D>::coordinate(i, d);
      v[i] = static_cast<NodeId>(linear_index(node_extents, n));
    }
    out.infos[static_cast<std::size_t>(c)].cell = c;
  }
  for (ElementId e = 0; e < m.element_count(); ++e) put(e);
  return out;
}

}  // namespace pillow
