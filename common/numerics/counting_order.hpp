#pragma once
/// @file counting_order.hpp
/// A stable counting sort by a small integer key: the order in which the
/// conformity checks (claim C2 and the external check) visit the facets of a
/// mesh, grouped by their smallest node, without sorting every facet.

#include <algorithm>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace pillow {

/// Indices grouped by key: group k is order[start[k] .. start[k + 1]), in increasing index.
struct CountingOrder {
  std::vector<std::size_t> order;  ///< the indices kept, by key, then by index
  std::vector<std::size_t> start;  ///< keys + 1 entries
  std::size_t groups() const { return start.size() - 1; }
  std::span<std::size_t> group(std::size_t k) { return {order.data() + start[k], start[k + 1] - start[k]}; }
};

/// The indices 0..n-1 in increasing key, and within a key in increasing index.
/// @param n       how many indices
/// @param keys    keys lie in [0, keys); an index whose key_of is keys or more is left out
/// @param key_of  key_of(i) -> std::size_t; called twice per index
/// @post order holds every index kept once; O(n + keys) time, n + keys words
template <class KeyOf>
CountingOrder counting_order(std::size_t n, std::size_t keys, KeyOf&& key_of) {
  CountingOrder out;
  out.start.assign(keys + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (const std::size_t k = key_of(i); k < keys) ++out.start[k + 1];
  for (std::size_t k = 0; k < keys; ++k) out.start[k + 1] += out.start[k];
  out.order.resize(out.start[keys]);
  // start[k] advances past key k's indices as they are placed, then every start shifts back by one key.
  for (std::size_t i = 0; i < n; ++i)
    if (const std::size_t k = key_of(i); k < keys) out.order[out.start[k]++] = i;
  for (std::size_t k = keys; k > 0; --k) out.start[k] = out.start[k - 1];
  out.start[0] = 0;
  return out;
}

/// A stable sort of the few entries of one group: insertion sort up to 32 of
/// them (no buffer to allocate, as std::stable_sort's), std::stable_sort beyond.
template <class It, class Less>
void stable_sort_group(It first, It last, Less less) {
  if (last - first > 32) {
    std::stable_sort(first, last, less);
    return;
  }
  for (It i = first; i != last; ++i)
    for (It j = i; j != first && less(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
}

}  // namespace pillow
