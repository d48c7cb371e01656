#pragma once
/// @file determinism.hpp
/// Claim C7 (SPEC §4): the same input gives bit-identical output. The kernel
/// has no randomness, no unordered containers and no threads, and smoothing's
/// threads keep its sweeps' order wherever two nodes share an element
/// (numerics/conflict_order.hpp); this compares two runs.

#include <cstring>
#include <string>

#include "../kernel/mesh.hpp"
#include "report.hpp"

namespace pillow::check {

/// Claim C7: two meshes are identical, bit for bit (same elements in the
/// same order, same node parameters and physical coordinates, same element records).
template <int D>
Report same_mesh(const Mesh<D>& a, const Mesh<D>& b);

extern template Report same_mesh<2>(const Mesh<2>& a, const Mesh<2>& b);
extern template Report same_mesh<3>(const Mesh<3>& a, const Mesh<3>& b);

}  // namespace pillow::check
