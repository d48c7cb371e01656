#pragma once
/// @file limited_memory_bfgs.hpp
/// Minimise a function of many variables: limited-memory BFGS (Nocedal and
/// Wright, Numerical Optimization, 2nd ed., Algorithm 7.4, the two-loop
/// recursion) on a gradient the caller computes, with a backtracking
/// (Armijo) line search. The joint counterpart of local_minimizer.hpp: the
/// smoother's patch step (smooth/worst_patch.hpp) moves all the nodes around
/// an element at once with it.
///
/// As in local_minimizer.hpp, the caller encodes every constraint in f:
/// f(z) = +inf wherever z is not acceptable, so every accepted iterate is
/// acceptable and lowers f.

#include <Eigen/Dense>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

namespace pillow {

struct LimitedMemoryBfgsOptions {
  int iterations = 100;    ///< gradient evaluations at most
  int memory = 8;          ///< correction pairs kept
  double max_step = 0.25;  ///< longest move of one variable per iteration (the variables are scaled by the caller)
  int backtracks = 40;     ///< line-search halvings
  double armijo = 1e-4;    ///< sufficient-decrease constant
};

/// Minimise f from z (f(z) = f0, finite).
/// @param z     start on entry (shape: n); on return the best point found.
/// @param f0    f(z) on entry.
/// @param f     Eigen::VectorXd -> double, +inf where not acceptable.
/// @param grad  Eigen::VectorXd -> Eigen::VectorXd (shape n), the gradient of f at a point where f is finite.
/// @return f at the returned z; at most f0, below f0 iff z moved.
/// @post z is the last accepted iterate; f was not necessarily evaluated there last (the caller re-applies z).
template <class F, class G>
double minimize_limited_memory_bfgs(Eigen::VectorXd& z, double f0, F&& f, G&& grad,
                                    const LimitedMemoryBfgsOptions& opt = {}) {
  using Vec = Eigen::VectorXd;
  double fz = f0;
  if (z.size() == 0 || !std::isfinite(f0)) return fz;
  std::deque<std::pair<Vec, Vec>> pairs;  // (s, y), oldest first
  Vec g = grad(z);
  for (int it = 0; it < opt.iterations && g.allFinite() && g.squaredNorm() > 0; ++it) {
    bool steepest = pairs.empty();
    for (int attempt = 0; attempt < 2; ++attempt) {
      // The two-loop recursion: d = -H g, H the inverse-Hessian estimate of the kept pairs.
      Vec d = -g;
      if (!steepest) {
        std::vector<double> alpha(pairs.size());
        for (std::size_t i = pairs.size(); i-- > 0;) {
          alpha[i] = pairs[i].first.dot(d) / pairs[i].second.dot(pairs[i].first);
          d -= alpha[i] * pairs[i].second;
        }
        const auto& [s, y] = pairs.back();
        d *= s.dot(y) / y.squaredNorm();
        for (std::size_t i = 0; i < pairs.size(); ++i) {
          const double beta = pairs[i].second.dot(d) / pairs[i].second.dot(pairs[i].first);
          d += (alpha[i] - beta) * pairs[i].first;
        }
      }
      if (!d.allFinite() || d.dot(g) >= 0) {
        if (steepest) return fz;
        steepest = true;
        continue;
      }
      const double longest = d.cwiseAbs().maxCoeff();
      if (steepest || longest > opt.max_step) d *= opt.max_step / longest;
      const double slope = d.dot(g);
      double t = 1;
      bool accepted = false;
      for (int b = 0; b <= opt.backtracks && !accepted; ++b, t *= 0.5) {
        const Vec trial = z + t * d;
        const double v = f(trial);
        if (v <= fz + opt.armijo * t * slope && v < fz) {
          const Vec gn = grad(trial);
          const Vec s = trial - z, y = gn - g;
          z = trial;
          fz = v;
          g = gn;
          if (s.dot(y) > 1e-12 * s.norm() * y.norm()) {
            pairs.emplace_back(s, y);
            if (static_cast<int>(pairs.size()) > opt.memory) pairs.pop_front();
          }
          accepted = true;
        }
      }
      if (accepted) break;
      if (steepest) return fz;  // no descent even along -g: a constraint or the minimum is here
      pairs.clear();
      steepest = true;
    }
  }
  return fz;
}

}  // namespace pillow
