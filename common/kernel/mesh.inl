#pragma once
/// @file mesh.inl
/// Bodies of mesh.hpp (instantiated in kernel2.cpp, kernel3.cpp).

#include <algorithm>

#include "mesh.hpp"

namespace pillow {

template <int D>
Mesh<D>::Mesh(std::shared_ptr<const StructuredGrid<D>> shared)
    : Mesh(shared, CellWindow<D>::whole(shared->extents())) {}

template <int D>
Mesh<D>::Mesh(std::shared_ptr<const StructuredGrid<D>> shared, const CellWindow<D>& window)
    : grid_(std::move(shared)), window_(window), whole_(window.is_whole(grid_->extents())) {
  const StructuredGrid<D>& grid = *grid_;
  for (int d = 0; d < D; ++d)
    if (window.lo[d] < 0 || window.hi[d] > grid.extent(d) || window.lo[d] >= window.hi[d])
      throw std::invalid_argument("the window is not a box of the grid's cells");
  const std::int64_t nn = window.node_count();
  original_nodes_ = static_cast<NodeId>(nn);
  param_.reserve(static_cast<std::size_t>(nn));
  if (whole_) {
    for (std::int64_t k = 0; k < nn; ++k) param_.push_back(grid.node_index_to_param(k));
    x_ = grid.uniform() ? param_ : grid.nodes();  // the uniform grid's nodes are at their indices
  } else {
    x_.reserve(static_cast<std::size_t>(nn));
    for (std::int64_t k = 0; k < nn; ++k) {
      const std::int64_t id = grid.node_id(window.node_of_local(k));
      param_.push_back(grid.node_index_to_param(id));
      x_.push_back(grid.node(id));
    }
  }
  node_elements_.resize(static_cast<std::size_t>(nn));
  const std::int64_t nc = window.cell_count();
  cell_elements_.resize(static_cast<std::size_t>(nc));
  const Index<D> node_extents = window.node_extents();
  for (std::int64_t local = 0; local < nc; ++local) {
    const Index<D> c = window.cell_of_local(local);
    Corners v{};
    for (int k = 0; k < Cube<D>::corners; ++k) {
      Index<D> n{};
      for (int d = 0; d < D; ++d) n[d] = c[d] - window.lo[d] + Cube<D>::coordinate(k, d);
      v[k] = static_cast<NodeId>(linear_index(node_extents, n));
    }
    ElementInfo info;
    info.cell = grid.cell_id(c);
    add_element(v, info);
  }
}

template <int D>
void Mesh<D>::place(NodeId n, const Point<D>& p) {
  param_[n] = p;
  x_[n] = grid_->map(p);
}

template <int D>
int Mesh<D>::layer(ElementId e, int d) const {
  return grid_->cell_index(info_[e].cell)[d];
}

template <int D>
typename Mesh<D>::FacetNodes Mesh<D>::facet_nodes(ElementId e, int f) const {
  FacetNodes out{};
  for (int k = 0; k < Cube<D>::corners_per_facet; ++k) out[k] = elements_[e][Cube<D>::facet_corner(f, k)];
  return out;
}

template <int D>
std::optional<Facet> Mesh<D>::across(ElementId e, int f) const {
  const FacetNodes fn = facet_nodes(e, f);
  for (ElementId o : node_elements_[fn[0]]) {
    if (o == e) continue;
    const int g = facet_with_nodes(o, fn);
    if (g >= 0) return Facet{o, g};
  }
  return std::nullopt;
}

template <int D>
bool Mesh<D>::on_window_side(ElementId e, int f) const {
  if (whole_) return false;
  const int a = Cube<D>::facet_axis(f);
  const bool high = Cube<D>::facet_side(f) != 0;
  const double plane = high ? window_.hi[a] : window_.lo[a];
  if (high ? window_.hi[a] == grid_->extent(a) : window_.lo[a] == 0) return false;
  for (NodeId n : facet_nodes(e, f))
    if (param_[n][a] != plane) return false;
  return true;
}

template <int D>
bool Mesh<D>::is_window_face(ElementId e, int f) const {
  if (!on_window_side(e, f) || e >= window_.cell_count()) return false;
  for (NodeId n : facet_nodes(e, f))
    if (!is_original_node(n)) return false;
  return true;
}

template <int D>
int Mesh<D>::facet_with_nodes(ElementId e, const FacetNodes& fn) const {
  unsigned mask = 0;  // corners of e that are in fn
  for (int k = 0; k < Cube<D>::corners; ++k)
    if (std::find(fn.begin(), fn.end(), elements_[e][k]) != fn.end()) mask |= 1u << k;
  for (int f = 0; f < Cube<D>::facets; ++f)
    if (Cube<D>::facet_mask(f) == mask) return f;
  return -1;
}

template <int D>
NodeId Mesh<D>::add_node(Point<D> p) {
  param_.push_back(p);
  x_.push_back(grid_->map(p));
  node_elements_.emplace_back();
  return static_cast<NodeId>(param_.size() - 1);
}

template <int D>
ElementId Mesh<D>::add_element(Corners v, ElementInfo info) {
  const ElementId e = static_cast<ElementId>(elements_.size());
  elements_.push_back(v);
  info_.push_back(info);
  for (NodeId n : v) node_elements_[n].push_back(e);
  const std::size_t slot = whole_ ? static_cast<std::size_t>(info.cell)
                                  : static_cast<std::size_t>(window_.local_cell(grid_->cell_index(info.cell)));
  cell_elements_[slot].push_back(e);
  return e;
}

template <int D>
void Mesh<D>::shrink_to_fit() {
  param_.shrink_to_fit();
  x_.shrink_to_fit();
  elements_.shrink_to_fit();
  info_.shrink_to_fit();
  node_elements_.shrink_to_fit();
}

template <int D>
void Mesh<D>::replace_node(ElementId e, NodeId from, NodeId to) {
  for (NodeId& n : elements_[e])
    if (n == from) n = to;
  auto& a = node_elements_[from];
  a.erase(std::remove(a.begin(), a.end(), e), a.end());
  node_elements_[to].push_back(e);
}

}  // namespace pillow
