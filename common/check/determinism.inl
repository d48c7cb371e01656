#pragma once
/// @file determinism.inl
/// Body of same_mesh() (determinism.hpp): claim C7.

#include "determinism.hpp"

namespace pillow::check {

template <int D>
Report same_mesh(const Mesh<D>& a, const Mesh<D>& b) {
  Report r;
  r.claim = Claim::Deterministic;
  if (a.element_count() != b.element_count() || a.node_count() != b.node_count()) {
    r.fail("the runs made " + std::to_string(a.element_count()) + " and " + std::to_string(b.element_count()) +
           " elements, " + std::to_string(a.node_count()) + " and " + std::to_string(b.node_count()) + " nodes");
    return r;
  }
  for (ElementId e = 0; e < a.element_count(); ++e)
    if (a.element(e) != b.element(e) || a.info(e).cell != b.info(e).cell ||
        a.info(e).created_pass != b.info(e).created_pass) {
      r.fail("element " + std::to_string(e) + " differs between the runs");
      break;
    }
  for (NodeId n = 0; n < a.node_count(); ++n)
    if (std::memcmp(a.param(n).data(), b.param(n).data(), sizeof(double) * D) != 0) {
      r.fail("node " + std::to_string(n) + " is placed differently by the runs");
      break;
    } else if (std::memcmp(a.x(n).data(), b.x(n).data(), sizeof(double) * D) != 0) {
      r.fail("node " + std::to_string(n) + " is placed alike but lies elsewhere after the runs (smoothing)");
      break;
    }
  return r;
}

}  // namespace pillow::check
