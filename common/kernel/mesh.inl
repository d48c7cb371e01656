#pragma once
/// @file mesh.inl
/// Bodies of mesh.hpp (instantiated in kernel2.cpp, kernel3.cpp).

#include <algorithm>

#include "mesh.hpp"

namespace pillow {

template <int D>
Mesh<D>::Mesh(std::shared_ptr<const StructuredGrid<D>> shared) : grid_(std::move(shared)) {
  const StructuredGrid<D>& grid = *grid_;
  const std::int64_t nn = grid.node_count();
  param_.reserve(static_cast<std::size_t>(nn));
  x_ = grid.nodes();
  for (std::int64_t k = 0; k < nn; ++k) param_.push_back(grid.node_index_to_param(k));
  node_elements_.resize(static_cast<std::size_t>(nn));
  const std::int64_t nc = grid.cell_count();
  cell_elements_.resize(static_cast<std::size_t>(nc));
  for (std::int64_t id = 0; id < nc; ++id) {
    const Index<D> c = grid.cell_index(id);
    Corners v{};
    for (int k = 0; k < Cube<D>::corners; ++k) {
      Index<D> n = c;
      for (int d = 0; d < D; ++d) n[d] += Cube<D>::coordinate(k, d);
      v[k] = static_cast<NodeId>(grid.node_id(n));
    }
    ElementInfo info;
    info.cell = id;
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
  cell_elements_[static_cast<std::size_t>(info.cell)].push_back(e);
  return e;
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
