/// @file domain_boundary.cpp
/// SPEC §3's domain-boundary rule (domain_boundary.hpp).

#include "domain_boundary.hpp"

namespace pillow {

bool pillow_boundary_face(const SlicePair& pair, int extent, BoundaryPlane plane) {
  if (plane.axis != pair.axis) return false;
  if (pair.full()) return true;
  return extent == 1 && plane.side == 1;
}

}  // namespace pillow
