#pragma once
/// @file local_minimizer.hpp
/// Minimise a function of one node's position: damped Newton steps on
/// finite-difference derivatives (Eigen), with a backtracking line search
/// and a compass-search fallback where the function is infinite nearby; or,
/// where the caller has the gradient (minimize_locally_by_gradient), the
/// same steps on it. The one node-at-a-time optimiser of the project: node
/// placement (node_placement.hpp, parametric space) and the untangler
/// (untangle.hpp) hand it a function, `optimize` (optimize.hpp, physical
/// space) a function and its gradient.
/// Many nodes at once: limited_memory_bfgs.hpp.
///
/// The caller encodes every constraint in f: f(p) = +inf wherever p is not
/// acceptable (an inverted corner, a quality floor crossed). A returned
/// position therefore always has f(p) <= f(p0), and f(p) < f(p0) if it moved.

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "point.hpp"

namespace pillow {

struct LocalMinimizerOptions {
  int iterations = 3;      ///< Newton iterations per call
  double max_step = 0.25;  ///< longest move per iteration, in units of `scale`
  double fd_step = 1e-4;   ///< finite-difference step, in units of `scale`
  int backtracks = 8;      ///< line-search halvings
};

template <int D>
struct LocalMinimum {
  Point<D> p;
  double f = 0;
  bool moved = false;
};

namespace detail {

/// True when a search from f0 can start: a finite start, a free axis and a positive length scale.
template <int D>
bool can_search(double f0, unsigned free, double scale) {
  return (free & ((1u << D) - 1)) && scale > 0 && std::isfinite(f0);
}

/// A search's lengths: its difference step, the least decrease that counts as one, and its longest step.
struct SearchLengths {
  double h, improvement, longest;
};
inline SearchLengths search_lengths(double f0, double scale, const LocalMinimizerOptions& opt) {
  return {opt.fd_step * scale, 1e-12 * std::abs(f0) + 1e-300, opt.max_step * scale};
}

/// The best of the 2 k compass moves of a quarter of `longest` from p along the free axes (k of them) where f
/// is below fp - improvement, or nullopt when none is.
template <int D, class F>
std::optional<Eigen::Matrix<double, D, 1>> compass_move(const Point<D>& p, double fp, unsigned free, double longest,
                                                        double improvement, F& f) {
  using Vec = Eigen::Matrix<double, D, 1>;
  double best = fp;
  Vec dir = Vec::Zero();
  for (int a = 0; a < D; ++a)
    for (double s : {-1.0, 1.0}) {
      if (!(free >> a & 1)) continue;
      const Vec step = s * 0.25 * longest * Vec::Unit(a);
      const double v = f(Point<D>(p + step));
      if (v < best) {
        best = v;
        dir = step;
      }
    }
  if (!(best < fp - improvement)) return std::nullopt;
  return dir;
}

/// The damped Newton direction for gradient g and Hessian `hess` (an identity row and column on every fixed
/// axis): the Newton step where the Hessian is positive definite and the step descends, else steepest descent
/// of length `longest`; at most `longest` long.
template <int D>
Eigen::Matrix<double, D, 1> newton_direction(const Eigen::Matrix<double, D, 1>& g,
                                             const Eigen::Matrix<double, D, D>& hess, double longest) {
  using Vec = Eigen::Matrix<double, D, 1>;
  const Eigen::LDLT<Eigen::Matrix<double, D, D>> ldlt(hess);
  const bool newton = ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all();
  Vec dir = newton ? Vec(ldlt.solve(-g)) : Vec(-g);
  if (!newton || !dir.allFinite() || dir.dot(g) >= 0) dir = -g * (longest / g.norm());
  if (dir.norm() > longest) dir *= longest / dir.norm();
  return dir;
}

/// Backtracking along dir from out.p (opt.backtracks halvings): out becomes the first trial below
/// out.f - improvement. @return whether one was.
template <int D, class F>
bool backtrack(const Eigen::Matrix<double, D, 1>& dir, double improvement, F& f, const LocalMinimizerOptions& opt,
               LocalMinimum<D>& out) {
  const Point<D> p = out.p;
  const double fp = out.f;
  double t = 1;
  for (int b = 0; b <= opt.backtracks; ++b, t *= 0.5) {
    const Point<D> trial = p + t * dir;
    const double v = f(trial);
    if (v < fp - improvement) {
      out = {trial, v, true};
      return true;
    }
  }
  return false;
}

}  // namespace detail

/// Minimise f over p0 + span{e_a : bit a of `free`}.
/// @param p0     start, with f(p0) = f0 (finite).
/// @param free   bit mask of the axes the node may move along.
/// @param scale  a length of the node's neighbourhood (e.g. its shortest edge).
/// @param f      Point<D> -> double, +inf where not acceptable.
/// @post result.f <= f0; result.moved iff result.f < f0.
template <int D, class F>
LocalMinimum<D> minimize_locally(const Point<D>& p0, double f0, unsigned free, double scale, F&& f,
                                 const LocalMinimizerOptions& opt = {}) {
  LocalMinimum<D> out{p0, f0, false};
  if (!detail::can_search<D>(f0, free, scale)) return out;
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  const detail::SearchLengths lengths = detail::search_lengths(f0, scale, opt);  // no structured binding: clang 14
  const double h = lengths.h, improvement = lengths.improvement, longest = lengths.longest;  // and lambdas
  auto unit = [](int a) { return Vec::Unit(a); };
  auto is_free = [&](int a) { return (free >> a & 1) != 0; };

  for (int it = 0; it < opt.iterations; ++it) {
    const Point<D> p = out.p;
    const double fp = out.f;
    // Central differences over the free axes; a fixed axis gets g = 0 and an
    // identity row in the Hessian, so the step never has a component there.
    Vec g = Vec::Zero();
    Mat hess = Mat::Identity();
    std::array<double, D> fplus{}, fminus{};
    bool finite = true;
    for (int a = 0; a < D && finite; ++a) {
      if (!is_free(a)) continue;
      fplus[a] = f(Point<D>(p + h * unit(a)));
      fminus[a] = f(Point<D>(p - h * unit(a)));
      finite = std::isfinite(fplus[a]) && std::isfinite(fminus[a]);
      g[a] = (fplus[a] - fminus[a]) / (2 * h);
      hess(a, a) = (fplus[a] - 2 * fp + fminus[a]) / (h * h);
    }
    for (int a = 0; a < D && finite; ++a)
      for (int b = a + 1; b < D && finite; ++b) {
        if (!is_free(a) || !is_free(b)) continue;
        const Vec pp = h * (unit(a) + unit(b)), pm = h * (unit(a) - unit(b));
        const double v1 = f(Point<D>(p + pp)), v2 = f(Point<D>(p + pm)), v3 = f(Point<D>(p - pm)),
                     v4 = f(Point<D>(p - pp));
        finite = std::isfinite(v1) && std::isfinite(v2) && std::isfinite(v3) && std::isfinite(v4);
        hess(a, b) = hess(b, a) = (v1 - v2 - v3 + v4) / (4 * h * h);
      }

    Vec dir;
    if (finite && g.norm() > 0) {
      dir = detail::newton_direction<D>(g, hess, longest);
    } else {
      // Infinite nearby (a constraint is active) or flat: the best compass move.
      const auto compass = detail::compass_move<D>(p, fp, free, longest, improvement, f);
      if (!compass) return out;
      dir = *compass;
    }
    if (!detail::backtrack<D>(dir, improvement, f, opt, out)) break;
  }
  return out;
}

/// A node's Hessian carried from one minimize_locally_by_gradient call to the next (its `kept` argument).
template <int D>
struct KeptHessian {
  Eigen::Matrix<double, D, D> matrix;
  bool known = false;
};

/// minimize_locally with the gradient of f given: the same damped Newton iterations, the Hessian from forward
/// differences of the gradient at the first iteration (1 + k gradients for k free axes, against 2 k^2 + 1
/// values of f an iteration for minimize_locally's differences; in 3D, k = 3: 4 against 19), symmetrised, and
/// from then on its BFGS update by the step and the gradient's change (1 gradient an iteration; differences
/// again after a compass move, or where the update would not keep it positive definite). Constraints stay in
/// f alone (the gradient is that of f's finite part), so where the Newton step's line search finds no lower
/// value (a constraint in the way), the compass move, as minimize_locally does where a difference meets one.
/// @param grad  (Point<D> p, Eigen::Matrix<double, D, 1>& g) -> bool: g = grad f(p), false where undefined
///              (then the compass move).
/// @param kept  null, or the Hessian a call before this one left for the same node and free axes: where it is
///              known, the first iteration starts from it instead of differences, and the call leaves its own
///              last Hessian there (unknown where the last iteration found no Newton step).
/// @post as minimize_locally's.
template <int D, class F, class G>
LocalMinimum<D> minimize_locally_by_gradient(const Point<D>& p0, double f0, unsigned free, double scale, F&& f,
                                             G&& grad, const LocalMinimizerOptions& opt = {},
                                             KeptHessian<D>* kept = nullptr) {
  LocalMinimum<D> out{p0, f0, false};
  if (!detail::can_search<D>(f0, free, scale)) return out;
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  const detail::SearchLengths lengths = detail::search_lengths(f0, scale, opt);  // no structured binding: clang 14
  const double h = lengths.h, improvement = lengths.improvement, longest = lengths.longest;  // and lambdas
  const Vec mask = Vec::NullaryExpr([free](Eigen::Index a) { return (free >> a & 1) ? 1.0 : 0.0; });
  // The Hessian by forward differences of the gradient g at p; false where a gradient is undefined.
  auto differenced = [&](const Point<D>& p, const Vec& g, Mat& hess) {
    hess.setZero();
    Vec ga;
    for (int a = 0; a < D; ++a) {
      if (!(free >> a & 1)) {  // a fixed axis: an identity row and column, so the step has no component there
        hess(a, a) = 1;
        continue;
      }
      if (!grad(Point<D>(p + h * Vec::Unit(a)), ga) || !ga.allFinite()) return false;
      hess.col(a) = (ga - g).cwiseProduct(mask) / h;
    }
    hess = (0.5 * (hess + hess.transpose())).eval();
    return true;
  };

  Vec g = Vec::Zero(), previous_g = Vec::Zero();
  Mat hess = Mat::Identity();
  bool fresh = true;    // the next Hessian by differences
  bool update = false;  // a step and the gradient's change to update it by (BFGS)
  if (kept && kept->known) {
    hess = kept->matrix;
    fresh = false;
  }
  Point<D> previous_p = p0;
  for (int it = 0; it < opt.iterations; ++it) {
    const Point<D> p = out.p;
    bool finite = grad(p, g) && g.allFinite();
    g = g.cwiseProduct(mask);
    if (finite && !fresh && update) {  // BFGS: H + y y^T / y.s - H s s^T H / s.H s, kept only where y.s > 0
      const Vec s = p - previous_p, y = g - previous_g, hs = hess * s;
      const double ys = y.dot(s), shs = s.dot(hs);
      if (ys > 0 && shs > 0)
        hess += y * y.transpose() / ys - hs * hs.transpose() / shs;
      else
        fresh = true;
    }
    if (finite && fresh) finite = differenced(p, g, hess);
    bool moved = false;
    if (finite && g.norm() > 0)
      moved = detail::backtrack<D>(detail::newton_direction<D>(g, hess, longest), improvement, f, opt, out);
    fresh = !moved;
    update = moved;
    previous_p = p;
    previous_g = g;
    if (kept) {
      kept->matrix = hess;
      kept->known = moved;
    }
    if (!moved) {
      const auto compass = detail::compass_move<D>(p, out.f, free, longest, improvement, f);
      if (!compass || !detail::backtrack<D>(*compass, improvement, f, opt, out)) break;
    }
  }
  return out;
}

}  // namespace pillow
