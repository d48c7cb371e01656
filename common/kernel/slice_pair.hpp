#pragma once
/// @file slice_pair.hpp
/// Slice pairs (thesis §2.3.1 "grabbing two sheets of hexes at a time", §2.2.1
/// "two columns of quads at a time"; SPEC §1 "Slice pair").
///
/// Along axis d the original layers are grouped {o, o+1}, {o+2, o+3}, ...
/// counted from the domain origin (offset o = 0, the default). With o = 1 the
/// first layer stands alone; an odd last layer forms a pair of one.
///
/// Three-refinement by sheet insertion is the same sweep with "pairs" of
/// width 1: every layer is its own full pair, and its shrink set gets a sheet
/// on both of its faces normal to the pass axis, which cuts each of its
/// elements in three (INTERPRETATIONS I24).

#include <vector>

namespace pillow {

struct SlicePair {
  int axis = 0;         ///< pass axis d (0-based)
  int first_layer = 0;  ///< lowest original layer index along d
  int layers = 2;       ///< 2, or 1 for a one-layer pair at either end (always 1 when width is 1)
  int width = 2;        ///< the pairs' width: 2 for two-refinement, 1 for three-refinement
  /// A pair as wide as the pairs of its refinement (SPEC §3's "full pair").
  bool full() const { return layers == width; }
  bool contains_layer(int l) const { return l >= first_layer && l < first_layer + layers; }
  bool operator==(const SlicePair&) const = default;
};

/// The slice pair that holds layer l of an axis with `extent` layers.
/// @param offset 0 or 1: parity of the first full pair's lowest layer (width 2 only).
/// @param width  2 (two-refinement) or 1 (three-refinement: every layer alone)
SlicePair slice_pair_of_layer(int axis, int extent, int offset, int l, int width = 2);

/// Every slice pair of an axis, in increasing order.
std::vector<SlicePair> slice_pairs(int axis, int extent, int offset, int width = 2);

}  // namespace pillow
