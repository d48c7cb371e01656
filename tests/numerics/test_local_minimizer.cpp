// numerics/local_minimizer.hpp: on a quadratic bowl the minimiser reaches
// the minimum; it never accepts a point where the function is infinite (a
// constraint), never moves along a fixed axis, and never returns a worse point.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/numerics/local_minimizer.hpp"

using namespace pillow;

TEST_CASE("local minimiser: a quadratic bowl's minimum in a few Newton steps") {
  const Point<3> centre(0.3, -0.2, 0.1);
  auto bowl = [&](const Point<3>& p) {
    const Point<3> d = p - centre;
    return 1 + d[0] * d[0] + 4 * d[1] * d[1] + 9 * d[2] * d[2] + d[0] * d[1];
  };
  LocalMinimizerOptions opt;
  opt.iterations = 10;
  const Point<3> start = Point<3>::Zero();
  const LocalMinimum<3> m = minimize_locally<3>(start, bowl(start), 0b111, 1.0, bowl, opt);
  CHECK(m.moved);
  CHECK((m.p - centre).norm() < 1e-6);
  CHECK(m.f == doctest::Approx(1.0));
}

TEST_CASE("local minimiser: a constraint (infinite values) is never crossed, fixed axes never move") {
  // The bowl's minimum at x = 1 lies beyond a wall at x = 0.5.
  auto walled = [](const Point<2>& p) {
    if (p[0] > 0.5) return std::numeric_limits<double>::infinity();
    return (p[0] - 1) * (p[0] - 1) + (p[1] - 0.25) * (p[1] - 0.25);
  };
  LocalMinimizerOptions opt;
  opt.iterations = 20;
  const Point<2> start(0, 0);
  const LocalMinimum<2> m = minimize_locally<2>(start, walled(start), 0b11, 1.0, walled, opt);
  CHECK(m.p[0] <= 0.5);
  CHECK(std::isfinite(m.f));
  CHECK(m.f < walled(start));
  // Axis 1 fixed: only x moves.
  const LocalMinimum<2> x_only = minimize_locally<2>(start, walled(start), 0b01, 1.0, walled, opt);
  CHECK(x_only.p[1] == 0);
  CHECK(x_only.p[0] > 0);
  // Nothing free, or an infinite start: the start is returned unmoved.
  CHECK_FALSE(minimize_locally<2>(start, walled(start), 0, 1.0, walled, opt).moved);
  CHECK_FALSE(minimize_locally<2>(Point<2>(1, 0), walled(Point<2>(1, 0)), 0b11, 1.0, walled, opt).moved);
}

TEST_CASE("local minimiser by gradient: the bowl's minimum, a wall never crossed, fixed axes never moved") {
  const Point<3> centre(0.3, -0.2, 0.1);
  auto bowl = [&](const Point<3>& p) {
    const Point<3> d = p - centre;
    return 1 + d[0] * d[0] + 4 * d[1] * d[1] + 9 * d[2] * d[2] + d[0] * d[1];
  };
  int gradients = 0;
  auto bowl_gradient = [&](const Point<3>& p, Eigen::Vector3d& g) {
    ++gradients;
    const Point<3> d = p - centre;
    g << 2 * d[0] + d[1], 8 * d[1] + d[0], 18 * d[2];
    return true;
  };
  LocalMinimizerOptions opt;
  opt.iterations = 10;
  const Point<3> start = Point<3>::Zero();
  const LocalMinimum<3> m = minimize_locally_by_gradient<3>(start, bowl(start), 0b111, 1.0, bowl, bowl_gradient, opt);
  CHECK(m.moved);
  CHECK((m.p - centre).norm() < 1e-6);
  CHECK(m.f == doctest::Approx(1.0));
  // The first iteration differences the gradient along each axis; the BFGS update needs one gradient after that.
  gradients = 0;
  opt.iterations = 2;
  minimize_locally_by_gradient<3>(start, bowl(start), 0b111, 1.0, bowl, bowl_gradient, opt);
  CHECK(gradients == 5);
  // A Hessian kept from the call before: no differences, one gradient an iteration; it still reaches the minimum.
  KeptHessian<3> kept;
  minimize_locally_by_gradient<3>(start, bowl(start), 0b111, 1.0, bowl, bowl_gradient, opt, &kept);
  CHECK(kept.known);  // its last iteration moved
  gradients = 0;
  const Point<3> near(0.2, -0.1, 0.0);
  const LocalMinimum<3> again =
      minimize_locally_by_gradient<3>(near, bowl(near), 0b111, 1.0, bowl, bowl_gradient, opt, &kept);
  CHECK(gradients == 2);
  CHECK((again.p - centre).norm() < 1e-3);

  // The bowl's minimum at x = 1 lies beyond a wall at x = 0.5 that only f knows of.
  auto walled = [](const Point<2>& p) {
    if (p[0] > 0.5) return std::numeric_limits<double>::infinity();
    return (p[0] - 1) * (p[0] - 1) + (p[1] - 0.25) * (p[1] - 0.25);
  };
  auto walled_gradient = [](const Point<2>& p, Eigen::Vector2d& g) {
    g << 2 * (p[0] - 1), 2 * (p[1] - 0.25);
    return true;
  };
  opt.iterations = 20;
  const Point<2> at(0, 0);
  const LocalMinimum<2> w = minimize_locally_by_gradient<2>(at, walled(at), 0b11, 1.0, walled, walled_gradient, opt);
  CHECK(w.p[0] <= 0.5);
  CHECK(w.p[0] > 0.4);  // it reaches the wall: the compass move goes on where the Newton step is refused
  CHECK(w.f < walled(at));
  const LocalMinimum<2> x_only =
      minimize_locally_by_gradient<2>(at, walled(at), 0b01, 1.0, walled, walled_gradient, opt);
  CHECK(x_only.p[1] == 0);
  CHECK(x_only.p[0] > 0);
  // Nothing free, an infinite start, or a gradient that is undefined everywhere with no lower compass point.
  CHECK_FALSE(minimize_locally_by_gradient<2>(at, walled(at), 0, 1.0, walled, walled_gradient, opt).moved);
  CHECK_FALSE(
      minimize_locally_by_gradient<2>(Point<2>(1, 0), walled(Point<2>(1, 0)), 0b11, 1.0, walled, walled_gradient, opt)
          .moved);
  auto undefined = [](const Point<2>&, Eigen::Vector2d&) { return false; };
  CHECK(minimize_locally_by_gradient<2>(at, walled(at), 0b11, 1.0, walled, undefined, opt).moved);  // compass moves
  const Point<2> bottom(0.5, 0.25);  // on the wall, at the lowest point left of it
  CHECK_FALSE(minimize_locally_by_gradient<2>(bottom, walled(bottom), 0b11, 1.0, walled, undefined, opt).moved);
}
