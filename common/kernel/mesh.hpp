#pragma once
/// @file mesh.hpp
/// A conformal mesh of D-cubes (quads for D = 2, hexes for D = 3) that keeps,
/// for each element, the original cell it descends from (SPEC §1 "Element").
///
/// Every element lists its 2^D nodes in the Cube<D> bit order, and its local
/// axis d is the grid's axis d: pillowing never rotates an element, because a
/// pillow element is carved from the shrink-set element it borders and takes
/// that element's orientation (thesis §2.1).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "../numerics/cube.hpp"
#include "cell_window.hpp"
#include "structured_grid.hpp"

namespace pillow {

using NodeId = std::int32_t;
using ElementId = std::int32_t;

/// What the refinement knows about one element.
struct ElementInfo {
  std::int64_t cell = 0;         ///< original cell it descends from
  std::int8_t created_pass = 0;  ///< 0: original cell; k: created by pass X_k
  /// Bit a set: the element is crossed by its original cell's dual sheet
  /// normal to axis a, i.e. it is not a thin element that a pillow created on
  /// a face normal to a (SPEC §1 "Congruence").
  std::uint8_t sheet_mask = 0xff;
  /// First pass (0-based) in whose shrink set the element was, or by whose
  /// pillow it was created; -1 if none (rule C, thesis §2.3.3).
  std::int8_t shrink_pass = -1;
};

/// A facet of an element: element id and local facet index (Cube<D>).
struct Facet {
  ElementId element = -1;
  int facet = -1;
  bool operator==(const Facet&) const = default;
  auto operator<=>(const Facet&) const = default;
};

template <int D>
class Mesh {
 public:
  using Corners = std::array<NodeId, Cube<D>::corners>;
  using FacetNodes = std::array<NodeId, Cube<D>::corners_per_facet>;

  /// The original grid as a mesh: one element per cell. The mesh shares the
  /// grid (its parametric-to-physical map and its boundary planes).
  explicit Mesh(std::shared_ptr<const StructuredGrid<D>> grid);
  /// The cells of `window` only, as elements 0, 1, ... in the grid's
  /// lexicographic order, and the window's nodes as nodes 0, 1, ... in the
  /// same order (cell_window.hpp). Parameters and physical points are the
  /// grid's. Beyond the window the mesh has no elements: a facet on a window
  /// side that is not a grid side has nothing across it.
  /// @throws std::invalid_argument unless the window lies in the grid, with at least one cell per axis.
  Mesh(std::shared_ptr<const StructuredGrid<D>> grid, const CellWindow<D>& window);

  const StructuredGrid<D>& grid() const { return *grid_; }
  const std::shared_ptr<const StructuredGrid<D>>& shared_grid() const { return grid_; }
  std::int32_t element_count() const { return static_cast<std::int32_t>(elements_.size()); }
  std::int32_t node_count() const { return static_cast<std::int32_t>(param_.size()); }
  /// The cells the mesh materialises (the whole grid unless made on a window).
  const CellWindow<D>& window() const { return window_; }
  /// Nodes 0 .. original_node_count()-1 are the grid's nodes of the window;
  /// the pillows create the rest.
  NodeId original_node_count() const { return original_nodes_; }
  bool is_original_node(NodeId n) const { return n < original_nodes_; }

  const Corners& element(ElementId e) const { return elements_[e]; }
  const ElementInfo& info(ElementId e) const { return info_[e]; }
  ElementInfo& info(ElementId e) { return info_[e]; }
  const std::vector<Corners>& elements() const { return elements_; }
  const std::vector<ElementInfo>& infos() const { return info_; }

  const Point<D>& param(NodeId n) const { return param_[n]; }
  const Point<D>& x(NodeId n) const { return x_[n]; }
  const std::vector<Point<D>>& points() const { return x_; }
  /// Move node n to parametric position p (and its physical image).
  void place(NodeId n, const Point<D>& p);

  /// Move node n in physical space only (smoothing, smooth/smooth.hpp): its
  /// parameter keeps the position placement gave it.
  void move_physical(NodeId n, const Point<D>& x) { x_[n] = x; }

  const std::vector<ElementId>& elements_of_node(NodeId n) const { return node_elements_[n]; }
  /// The elements descending from original cell `cell` (a grid cell id); none for a cell beyond the window.
  const std::vector<ElementId>& elements_of_cell(std::int64_t cell) const {
    if (whole_) return cell_elements_[static_cast<std::size_t>(cell)];
    const Index<D> c = grid_->cell_index(cell);
    return window_.contains(c) ? cell_elements_[static_cast<std::size_t>(window_.local_cell(c))] : no_elements_;
  }

  /// Original-cell layer of element e along axis d.
  int layer(ElementId e, int d) const;

  /// The nodes of facet f of e, in the facet's bit order (Cube<D>::facet_corner).
  FacetNodes facet_nodes(ElementId e, int f) const;

  /// The element on the other side of facet f of e, and its facet index;
  /// nullopt when f lies on the domain boundary.
  std::optional<Facet> across(ElementId e, int f) const;

  /// True when facet f of e lies on a side of the mesh's window that is not a side of the grid (cell_window.hpp).
  bool on_window_side(ElementId e, int f) const;
  /// True when facet f of e lies on a window side inside the grid and is the grid's own face there: e is an
  /// original element and the facet's nodes are the grid's. Beyond it lies the grid's next cell, implicit and
  /// untouched, whose face it matches node for node: the claims take it as an interior face.
  bool is_window_face(ElementId e, int f) const;
  /// Local facet of e whose node set equals fn, or -1.
  int facet_with_nodes(ElementId e, const FacetNodes& fn) const;

  /// @param p taken by value: it may refer into this mesh's own storage.
  NodeId add_node(Point<D> p);

  /// @param v, info  taken by value: they may refer into this mesh's own storage.
  ElementId add_element(Corners v, ElementInfo info);

  /// Replace node `from` by node `to` in element e (incidence kept in step).
  void replace_node(ElementId e, NodeId from, NodeId to);

  /// Give back the spare capacity of the per-node and per-element arrays (what their growth by doubling left), e.g.
  /// once a refinement is complete and before its checks allocate theirs. Changes no id, position or incidence.
  void shrink_to_fit();

 private:
  std::shared_ptr<const StructuredGrid<D>> grid_;
  CellWindow<D> window_;
  bool whole_ = true;  ///< window_ is the whole grid: a cell's id is its slot in cell_elements_
  NodeId original_nodes_ = 0;
  std::vector<ElementId> no_elements_;
  std::vector<Point<D>> param_;
  std::vector<Point<D>> x_;
  std::vector<Corners> elements_;
  std::vector<ElementInfo> info_;
  std::vector<std::vector<ElementId>> node_elements_;
  std::vector<std::vector<ElementId>> cell_elements_;
};

/// The physical corner points of element e, in the internal Cube<D> order.
template <int D>
CornerPoints<D> corner_points(const Mesh<D>& mesh, ElementId e) {
  CornerPoints<D> x;
  const auto& v = mesh.element(e);
  for (int c = 0; c < Cube<D>::corners; ++c) x[c] = mesh.x(v[c]);
  return x;
}

extern template class Mesh<2>;
extern template class Mesh<3>;

}  // namespace pillow
