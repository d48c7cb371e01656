/// @file slice_pair.cpp
/// Slice pairs (slice_pair.hpp).

#include "slice_pair.hpp"

namespace pillow {

SlicePair slice_pair_of_layer(int axis, int extent, int offset, int l, int width) {
  SlicePair p;
  p.axis = axis;
  p.width = width;
  if (width == 1) {
    p.first_layer = l;
    p.layers = 1;
    return p;
  }
  if (offset == 1 && l == 0) {
    p.first_layer = 0;
    p.layers = 1;
    return p;
  }
  p.first_layer = l - ((l - offset) & 1);
  p.layers = p.first_layer + 1 < extent ? 2 : 1;
  return p;
}

std::vector<SlicePair> slice_pairs(int axis, int extent, int offset, int width) {
  std::vector<SlicePair> out;
  for (int l = 0; l < extent;) {
    SlicePair p = slice_pair_of_layer(axis, extent, offset, l, width);
    out.push_back(p);
    l = p.first_layer + p.layers;
  }
  return out;
}

}  // namespace pillow
