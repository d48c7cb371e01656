#pragma once
/// @file cell_window.hpp
/// A box of a structured grid's cells, lo <= c < hi: the part of the grid a
/// mesh materialises (mesh.hpp). The whole grid is the window of every
/// refinement but a windowed one (refinement_window.hpp), which leaves the
/// cells beyond the window implicit: the grid is their data.
///
/// The window keeps the grid's own indices and parametric coordinates (a
/// window's cell c still occupies [c, c+1]^D), so arithmetic inside it is the
/// whole grid's, bit for bit. Only the numbering of its elements and nodes is
/// its own: both are the grid's lexicographic order restricted to the window,
/// so every comparison of two ids keeps its outcome.

#include <cstdint>
#include <stdexcept>

#include "../numerics/index_box.hpp"
#include "../numerics/point.hpp"

namespace pillow {

/// Thrown by a refinement on a window when a shrink set reaches a side of
/// the window that is not a side of the grid, where the mesh ends but the
/// domain does not: the window is too small for the refinement, which is run
/// again on a larger one (refinement_window.hpp).
struct WindowTooSmall : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <int D>
struct CellWindow {
  Index<D> lo{};  ///< first cell per axis
  Index<D> hi{};  ///< one past the last cell per axis

  /// The window of every cell of a grid of `extents`.
  static CellWindow whole(const Index<D>& extents) { return CellWindow{Index<D>{}, extents}; }

  Index<D> extents() const {
    Index<D> e{};
    for (int d = 0; d < D; ++d) e[d] = hi[d] - lo[d];
    return e;
  }
  /// Cells per axis plus one: the window's nodes.
  Index<D> node_extents() const {
    Index<D> e = extents();
    for (int d = 0; d < D; ++d) ++e[d];
    return e;
  }
  std::int64_t cell_count() const {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) n *= hi[d] - lo[d];
    return n;
  }
  std::int64_t node_count() const {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) n *= hi[d] - lo[d] + 1;
    return n;
  }
  bool contains(const Index<D>& c) const {
    for (int d = 0; d < D; ++d)
      if (c[d] < lo[d] || c[d] >= hi[d]) return false;
    return true;
  }
  /// True when the window is every cell of a grid of `extents`.
  bool is_whole(const Index<D>& extents) const { return lo == Index<D>{} && hi == extents; }
  /// The window's own number of its cell c (lexicographic, axis 0 fastest).
  /// @pre contains(c)
  std::int64_t local_cell(const Index<D>& c) const {
    Index<D> k{};
    for (int d = 0; d < D; ++d) k[d] = c[d] - lo[d];
    return linear_index(extents(), k);
  }
  /// The grid index of the window's cell number `local`.
  Index<D> cell_of_local(std::int64_t local) const {
    Index<D> c = multi_index(extents(), local);
    for (int d = 0; d < D; ++d) c[d] += lo[d];
    return c;
  }
  /// The grid index of the window's node number `local`.
  Index<D> node_of_local(std::int64_t local) const {
    Index<D> n = multi_index(node_extents(), local);
    for (int d = 0; d < D; ++d) n[d] += lo[d];
    return n;
  }
  /// A cell of a grid of `extents` outside the window: on the first axis the window cuts, just below it or just
  /// past it, every other index 0.
  /// @pre !is_whole(extents)
  Index<D> first_cell_beyond(const Index<D>& extents) const {
    Index<D> k{};
    for (int d = 0; d < D; ++d) {
      if (lo[d] > 0) {
        k[d] = lo[d] - 1;
        return k;
      }
      if (hi[d] < extents[d]) {
        k[d] = hi[d];
        return k;
      }
    }
    return k;
  }
  bool operator==(const CellWindow&) const = default;
};

}  // namespace pillow
