#pragma once
/// @file node_star.hpp
/// The corners that move with one node: in each element at the node, the
/// node's own corner and its D edge neighbours' (every other corner's edges
/// do not touch the node). A smoother judges a move of the node by these
/// corners alone; the other corners of the same elements are a fixed floor.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "../quality/metrics.hpp"
#include "smoothing_problem.hpp"

namespace pillow {

template <int D>
struct NodeStar {
  NodeId node = -1;
  std::vector<std::pair<ElementId, int>> corners;  ///< (element, local corner of the node)

  NodeStar(const SmoothingProblem<D>& p, NodeId n);

  /// Minimum scaled Jacobian of the corners that do not move with the node (every corner of its elements but
  /// the node's own and its D edge neighbours'), at the problem's current positions; NaN corners are skipped.
  double fixed_floor(const SmoothingProblem<D>& p) const;
  /// Minimum scaled Jacobian of the corners that move with the node (for_each_moving), at the problem's
  /// current positions: -inf when one is NaN, +inf when there are none.
  double moving_min(const SmoothingProblem<D>& p) const;

  /// Calls visit(A) with the Jacobian matrix of every moving corner, at the
  /// problem's current positions; stops early when visit returns false.
  template <class Visit>
  void for_each_moving(const SmoothingProblem<D>& p, Visit&& visit) const {
    for (const auto& [e, k] : corners) {
      const CornerPoints<D> x = p.corners(e);
      for (int d = -1; d < D; ++d)
        if (!visit(corner_jacobian<D>(x, d < 0 ? k : Cube<D>::neighbour(k, d)))) return;
    }
  }

  /// for_each_moving with each corner's scaled determinant: visit(A, q), q = scaled_determinant(A) bit for bit,
  /// the lengths of the edges that do not end at the node measured once per star (at the first call), each of
  /// the D edges at it once per element and call (MovingCornerLengths).
  /// @pre between calls, no node of the star's elements but `node` has moved (a node's turn of a sweep).
  template <class Visit>
  void for_each_moving_scaled(const SmoothingProblem<D>& p, Visit&& visit) const {
    const bool first = lengths_.empty();
    lengths_.resize(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const int k = corners[i].second;
      const CornerPoints<D> x = p.corners(corners[i].first);
      if (first)
        lengths_[i].start(x, k);
      else
        lengths_[i].move(x, k);
      for (int d = -1; d < D; ++d) {
        const Eigen::Matrix<double, D, D> a = corner_jacobian<D>(x, d < 0 ? k : Cube<D>::neighbour(k, d));
        if (!visit(a, scaled_determinant<D>(a, lengths_[i].of(d)))) return;
      }
    }
  }
  /// Calls visit(A) with the centre Jacobian (Verdict's principal axes,
  /// quality/metrics.hpp) of every hex at the node; nothing in 2D.
  template <class Visit>
  void for_each_centre(const SmoothingProblem<D>& p, Visit&& visit) const {
    if constexpr (D == 3)
      for (const auto& [e, k] : corners)
        if (!visit(centre_jacobian<D>(p.corners(e)))) return;
  }
  /// The gradient, with respect to the node's physical position, of the sum of term(A, q) over what
  /// for_each_moving and for_each_centre visit, at the problem's current positions.
  /// @param term_gradient  (A, D x D matrix& dT) -> bool: dT = d term / d A, false where the term is undefined
  ///                       (optimize.hpp's smoothing_term_gradient).
  /// @return nullopt where term_gradient is false for a corner or a centre.
  template <class TermGradient>
  std::optional<Point<D>> gradient(const SmoothingProblem<D>& p, TermGradient&& term_gradient) const {
    Point<D> g = Point<D>::Zero();
    Eigen::Matrix<double, D, D> dt;
    for (const auto& [e, k] : corners) {
      const CornerPoints<D> x = p.corners(e);
      for (int d = -1; d < D; ++d) {
        const int c = d < 0 ? k : Cube<D>::neighbour(k, d);
        if (!term_gradient(corner_jacobian<D>(x, c), dt)) return std::nullopt;
        g += corner_jacobian_gradient_at<D>(c, k, dt);
      }
      if constexpr (D == 3) {
        if (!term_gradient(centre_jacobian<D>(x), dt)) return std::nullopt;
        g += centre_jacobian_gradient_at<D>(k, dt);
      }
    }
    return g;
  }

 private:
  /// Per element of `corners`: the column lengths of its moving corners (for_each_moving_scaled).
  mutable std::vector<MovingCornerLengths<D>> lengths_;
};

extern template struct NodeStar<2>;
extern template struct NodeStar<3>;

}  // namespace pillow
