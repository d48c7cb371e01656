#pragma once
/// @file cube.hpp
/// Reference D-cube topology, computed from bits (never typed in).
///
/// Corner `c` of the reference cube [0,1]^D has coordinate x_d = (c >> d) & 1.
/// Facet `f = 2*axis + side` is the facet x_axis = side; its opposite is f ^ 1.
/// The corners of facet f, listed in increasing order of the remaining bits,
/// form a (D-1)-cube in the same bit order, so facets of facets (ridges) are
/// computed by the same rule one dimension down.
///
/// This is the project's single internal vertex order (thesis Fig. 1-1 walks
/// "the 3 hexahedron edges sharing n" of each corner: those are the corners
/// c ^ (1 << d)). VTK and Gmsh orders are reached only through the named
/// permutations in io/vertex_order.hpp.

#include <array>
#include <cstdint>

namespace pillow {

template <int D>
struct Cube {
  static_assert(D >= 1 && D <= 3, "Cube<D> is used for D = 1, 2, 3");
  static constexpr int dim = D;
  static constexpr int corners = 1 << D;
  static constexpr int facets = 2 * D;
  static constexpr int corners_per_facet = 1 << (D - 1);
  /// Edges: one per corner with x_d = 0 and axis d.
  static constexpr int edges = D * corners / 2;

  /// Calls f(i, c, k) for every edge i (0 <= i < edges) from corner c (x_d = 0) to k = neighbour(c, d), each
  /// edge once, in increasing order of c, then d.
  template <class F>
  static constexpr void for_each_edge(F&& f) {
    int i = 0;
    for (int c = 0; c < corners; ++c)
      for (int d = 0; d < D; ++d)
        if (!coordinate(c, d)) f(i++, c, neighbour(c, d));
  }

  /// The index for_each_edge gives the edge at corner c along axis d (from either end).
  static constexpr int edge(int c, int d) {
    const int from = c & ~(1 << d);
    int i = 0;
    for (int e = 0; e < from; ++e)
      for (int a = 0; a < D; ++a) i += !coordinate(e, a);
    for (int a = 0; a < d; ++a) i += !coordinate(from, a);
    return i;
  }

  /// Coordinate x_d (0 or 1) of corner c.
  static constexpr int coordinate(int c, int d) { return (c >> d) & 1; }
  /// The corner reached from c along the edge in axis d.
  static constexpr int neighbour(int c, int d) { return c ^ (1 << d); }
  /// Facet index of the facet x_axis = side.
  static constexpr int facet(int axis, int side) { return 2 * axis + side; }
  static constexpr int facet_axis(int f) { return f >> 1; }
  static constexpr int facet_side(int f) { return f & 1; }
  static constexpr int opposite_facet(int f) { return f ^ 1; }

  /// The k-th corner (0 <= k < corners_per_facet) of facet f: the bits of k
  /// fill the axes other than facet_axis(f), in increasing order, and the
  /// facet's side is inserted at facet_axis(f).
  static constexpr int facet_corner(int f, int k) {
    const int a = facet_axis(f);
    const int low = k & ((1 << a) - 1);
    const int high = (k >> a) << (a + 1);
    return high | (facet_side(f) << a) | low;
  }
  /// Inverse of facet_corner for a corner on facet f: drop bit facet_axis(f).
  static constexpr int position_in_facet(int f, int c) {
    const int a = facet_axis(f);
    return ((c >> (a + 1)) << a) | (c & ((1 << a) - 1));
  }
  /// Bit c set for every corner c of facet f.
  static constexpr unsigned facet_mask(int f) {
    unsigned m = 0;
    for (int k = 0; k < corners_per_facet; ++k) m |= 1u << facet_corner(f, k);
    return m;
  }
  /// True when corner c lies on facet f.
  static constexpr bool on_facet(int f, int c) { return coordinate(c, facet_axis(f)) == facet_side(f); }

  /// Sign of the orientation that the outward normal induces on facet f,
  /// relative to the facet's own bit order: (-1)^(axis + side + 1).
  /// Derivation: the boundary of [0,1]^D is sum_a sum_s (-1)^(a+s+1) [x_a = s]
  /// with 0-based axes (in 2D: bottom +, right +, top -, left -, which is the
  /// counter-clockwise boundary 0 -> 1 -> 3 -> 2). Recomputed in tests/test_cube.cpp.
  static constexpr int facet_orientation(int f) { return ((facet_axis(f) + facet_side(f) + 1) & 1) ? -1 : 1; }
};

/// Gray code: the k-th corner of a square walked as a cycle (0,1,3,2).
constexpr int gray(int k) { return k ^ (k >> 1); }

// Identities that every other file relies on.
static_assert(Cube<3>::corners == 8 && Cube<3>::facets == 6 && Cube<3>::corners_per_facet == 4);
static_assert(Cube<2>::corners == 4 && Cube<2>::facets == 4 && Cube<2>::corners_per_facet == 2);
static_assert(Cube<3>::facet_corner(Cube<3>::facet(0, 1), 3) == 7);
static_assert(Cube<3>::facet_corner(Cube<3>::facet(1, 0), 3) == 5);
static_assert(Cube<3>::facet_corner(Cube<3>::facet(2, 1), 0) == 4);
static_assert(Cube<3>::opposite_facet(Cube<3>::facet(2, 0)) == Cube<3>::facet(2, 1));
static_assert(Cube<3>::position_in_facet(3, Cube<3>::facet_corner(3, 2)) == 2);
static_assert(Cube<2>::facet_orientation(Cube<2>::facet(1, 0)) == 1);
static_assert(Cube<2>::facet_orientation(Cube<2>::facet(0, 0)) == -1);
static_assert(Cube<3>::edges == 12 && Cube<2>::edges == 4 && Cube<1>::edges == 1);
static_assert([] {
  int n = 0;
  Cube<3>::for_each_edge([&](int i, int c, int k) { n += i == n && c < k && __builtin_popcount(c ^ k) == 1; });
  return n;
}() == Cube<3>::edges);
/// True when Cube<D>::edge(c, d) is for_each_edge's index of the edge at c along d, from either end.
template <int D>
constexpr bool edge_indices_agree() {
  bool ok = true;
  Cube<D>::for_each_edge([&](int i, int c, int k) {
    for (int d = 0; d < D; ++d)
      if (Cube<D>::neighbour(c, d) == k) ok = ok && Cube<D>::edge(c, d) == i && Cube<D>::edge(k, d) == i;
  });
  return ok;
}
static_assert(edge_indices_agree<2>() && edge_indices_agree<3>());
static_assert(gray(2) == 3 && gray(3) == 2);
static_assert(Cube<3>::facet_mask(Cube<3>::facet(2, 1)) == 0xf0 && Cube<2>::facet_mask(Cube<2>::facet(0, 0)) == 0x5);

}  // namespace pillow
