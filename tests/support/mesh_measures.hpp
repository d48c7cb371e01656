#pragma once
/// @file mesh_measures.hpp
/// Small measures the tests compare: the smallest scaled Jacobian of a mesh,
/// the unit D-cube's corners, occurrences of a string.

#include <algorithm>
#include <limits>
#include <string>

#include "common/kernel/mesh.hpp"
#include "common/numerics/corner_jacobian.hpp"
#include "common/numerics/cube.hpp"
#include "common/quality/element_quality.hpp"
#include "common/quality/metrics.hpp"

namespace pillow_test {

/// The smallest scaled corner Jacobian over the elements of `m` (2 if it has none).
template <int D>
double min_sj(const pillow::Mesh<D>& m) {
  double q = 2;
  for (pillow::ElementId e = 0; e < m.element_count(); ++e) q = std::min(q, pillow::element_scaled_jacobian(m, e));
  return q;
}

/// The smallest of Verdict's scaled Jacobian (a hex's centre beside its
/// corners) over the elements of `m` (2 if it has none).
template <int D>
double min_verdict_sj(const pillow::Mesh<D>& m) {
  double q = 2;
  for (pillow::ElementId e = 0; e < m.element_count(); ++e)
    q = std::min(q, pillow::element_metrics<D>(pillow::corner_points(m, e)).verdict_scaled_jacobian);
  return q;
}

/// The smallest scaled corner Jacobian in parametric space (the elements' corners at their nodes' parameters; 2 if
/// it has none).
template <int D>
double min_parametric_sj(const pillow::Mesh<D>& m) {
  double q = 2;
  for (pillow::ElementId e = 0; e < m.element_count(); ++e) {
    pillow::CornerPoints<D> u;
    for (int c = 0; c < pillow::Cube<D>::corners; ++c) u[c] = m.param(m.element(e)[c]);
    q = std::min(q, pillow::scaled_jacobian<D>(u));
  }
  return q;
}

/// The shortest edge over the elements of `m` (physical space; +inf if it has none).
template <int D>
double shortest_edge(const pillow::Mesh<D>& m) {
  double l = std::numeric_limits<double>::infinity();
  for (pillow::ElementId e = 0; e < m.element_count(); ++e) {
    const pillow::CornerPoints<D> x = pillow::corner_points(m, e);
    for (int c = 0; c < pillow::Cube<D>::corners; ++c)
      for (int d = 0; d < D; ++d) l = std::min(l, (x[pillow::Cube<D>::neighbour(c, d)] - x[c]).norm());
  }
  return l;
}

/// The unit D-cube scaled by h, corners in Cube<D> order.
template <int D>
pillow::CornerPoints<D> cube(double h = 1) {
  pillow::CornerPoints<D> x;
  for (int c = 0; c < pillow::Cube<D>::corners; ++c)
    for (int d = 0; d < D; ++d) x[c][d] = h * pillow::Cube<D>::coordinate(c, d);
  return x;
}

/// How often `what` occurs in `text` (overlapping occurrences counted).
inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace pillow_test
