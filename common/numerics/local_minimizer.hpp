#pragma once
/// @file local_minimizer.hpp
/// Minimise a function of one node's position: damped Newton steps on
/// finite-difference derivatives (Eigen), with a backtracking line search
/// and a compass-search fallback where the function is infinite nearby. The
/// one node-at-a-time optimiser of the project: node placement
/// (node_placement.hpp, parametric space) and the smoothers (optimize.hpp,
/// untangle.hpp, physical space) differ only in the function they hand it.
/// Many nodes at once: limited_memory_bfgs.hpp.
///
/// The caller encodes every constraint in f: f(p) = +inf wherever p is not
/// acceptable (an inverted corner, a quality floor crossed). A returned
/// position therefore always has f(p) <= f(p0), and f(p) < f(p0) if it moved.

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>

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
  if (!(free & ((1u << D) - 1)) || !(scale > 0) || !std::isfinite(f0)) return out;
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  const double h = opt.fd_step * scale;
  const double improvement = 1e-12 * std::abs(f0) + 1e-300;
  const double longest = opt.max_step * scale;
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
      const Eigen::LDLT<Mat> ldlt(hess);
      const bool newton = ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all();
      dir = newton ? Vec(ldlt.solve(-g)) : Vec(-g);
      if (!newton || !dir.allFinite() || dir.dot(g) >= 0) dir = -g * (longest / g.norm());
    } else {
      // Infinite nearby (a constraint is active) or flat: the best compass move.
      double best = fp;
      dir = Vec::Zero();
      for (int a = 0; a < D; ++a)
        for (double s : {-1.0, 1.0}) {
          if (!is_free(a)) continue;
          const Vec step = s * 0.25 * longest * unit(a);
          const double v = f(Point<D>(p + step));
          if (v < best) {
            best = v;
            dir = step;
          }
        }
      if (!(best < fp - improvement)) return out;
    }
    if (dir.norm() > longest) dir *= longest / dir.norm();

    bool accepted = false;
    double t = 1;
    for (int b = 0; b <= opt.backtracks && !accepted; ++b, t *= 0.5) {
      const Point<D> trial = p + t * dir;
      const double v = f(trial);
      if (v < fp - improvement) {
        out = {trial, v, true};
        accepted = true;
      }
    }
    if (!accepted) break;
  }
  return out;
}

}  // namespace pillow
