// smooth/optimize.hpp: on a grid with a sheared interior node the optimiser
// raises the minimum scaled Jacobian (with each objective) and never lowers it;
// each objective's gradient, per term and summed over a node's star, against
// central differences.
#include <doctest/doctest.h>

#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "common/smooth/optimize.hpp"
#include "common/smooth/settled_nodes.hpp"
#include "common/smooth/smooth.hpp"

using namespace pillow;

TEST_CASE("optimize: a sheared node is moved back, the minimum scaled Jacobian rises") {
  for (SmoothObjective objective :
       {SmoothObjective::MinScaledJacobian, SmoothObjective::InverseMeanRatio, SmoothObjective::Condition}) {
    const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{3, 3, 3});
    Mesh<3> mesh(grid);
    const NodeId inner = static_cast<NodeId>(grid->node_id({1, 1, 1}));
    mesh.move_physical(inner, Point<3>(1.35, 1.3, 0.8));
    SmoothOptions o;
    o.method = SmoothMethod::Optimize;
    o.scope = SmoothScope::All;
    o.objective = objective;
    const SmoothReport r = smooth(mesh, o);
    CAPTURE(std::string(to_string(objective)));
    CHECK(r.min_scaled_jacobian_after > r.min_scaled_jacobian_before);
    CHECK(r.min_scaled_jacobian_after > 0.9);
    CHECK(r.moved_nodes >= 1);
  }
}

namespace {

/// Checks smoothing_term_gradient against central differences of smoothing_term on random positive matrices.
template <int D>
void check_term_gradients(SmoothObjective objective, std::mt19937& rng) {
  std::uniform_real_distribution<double> jiggle(-0.3, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, D, D> a = Eigen::Matrix<double, D, D>::Identity();
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) a(i, j) += jiggle(rng);
    auto term = [&](const Eigen::Matrix<double, D, D>& m) {
      return smoothing_term<D>(objective, m, scaled_determinant<D>(m));
    };
    Eigen::Matrix<double, D, D> dt;
    REQUIRE(smoothing_term_gradient<D>(objective, a, dt));
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) {
        constexpr double h = 1e-6;
        Eigen::Matrix<double, D, D> plus = a, minus = a;
        plus(i, j) += h;
        minus(i, j) -= h;
        CAPTURE(D);
        CAPTURE(i);
        CAPTURE(j);
        CHECK(dt(i, j) == doctest::Approx((term(plus) - term(minus)) / (2 * h)).epsilon(1e-5).scale(1));
      }
    // Where the term is undefined (an inverted matrix) the gradient says so.
    Eigen::Matrix<double, D, D> inverted = a;
    inverted.col(0) = -inverted.col(0);
    CHECK_FALSE(smoothing_term_gradient<D>(objective, inverted, dt));
  }
}

}  // namespace

TEST_CASE("optimize: each objective's term gradient against central differences, 2D and 3D") {
  std::mt19937 rng(20261223);
  for (SmoothObjective objective :
       {SmoothObjective::MinScaledJacobian, SmoothObjective::InverseMeanRatio, SmoothObjective::Condition}) {
    CAPTURE(std::string(to_string(objective)));
    check_term_gradients<2>(objective, rng);
    check_term_gradients<3>(objective, rng);
  }
}

TEST_CASE("optimize: a node star's gradient is the derivative of the sum the objective adds up") {
  // A 3^3 grid whose interior node is pushed off centre; the star's sum of terms over its moving corners and centres,
  // differenced at that node, against NodeStar::gradient.
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{2, 2, 2});
  Mesh<3> mesh(grid);
  const NodeId inner = static_cast<NodeId>(grid->node_id({1, 1, 1}));
  mesh.move_physical(inner, Point<3>(1.2, 0.85, 1.1));
  SmoothingProblem<3> p = smoothing_problem(mesh, SmoothScope::All);
  const NodeStar<3> star(p, inner);
  for (SmoothObjective objective :
       {SmoothObjective::MinScaledJacobian, SmoothObjective::InverseMeanRatio, SmoothObjective::Condition}) {
    auto sum = [&](const Point<3>& x) {
      p.x[inner] = x;
      double s = 0;
      auto add = [&](const Eigen::Matrix3d& a) {
        s += smoothing_term<3>(objective, a, scaled_determinant<3>(a));
        return true;
      };
      star.for_each_moving(p, add);
      star.for_each_centre(p, add);
      return s;
    };
    const Point<3> x0 = p.x[inner];
    p.x[inner] = x0;
    const std::optional<Point<3>> g = star.gradient(
        p, [&](const Eigen::Matrix3d& a, Eigen::Matrix3d& dt) { return smoothing_term_gradient<3>(objective, a, dt); });
    REQUIRE(g.has_value());
    CAPTURE(std::string(to_string(objective)));
    for (int d = 0; d < 3; ++d) {
      constexpr double h = 1e-6;
      const double plus = sum(x0 + h * Point<3>::Unit(d)), minus = sum(x0 - h * Point<3>::Unit(d));
      CHECK((*g)[d] == doctest::Approx((plus - minus) / (2 * h)).epsilon(1e-5).scale(1));
    }
    p.x[inner] = x0;
  }
  // An inverted corner at the node: the gradient is undefined.
  p.x[inner] = Point<3>(2.5, 1, 1);
  CHECK_FALSE(star.gradient(p,
                            [](const Eigen::Matrix3d& a, Eigen::Matrix3d& dt) {
                              return smoothing_term_gradient<3>(SmoothObjective::MinScaledJacobian, a, dt);
                            })
                  .has_value());
}

namespace {

/// On a grid of `extents` cells with every node jiggled: at each node, min(fixed_floor, moving_min) is the
/// minimum scaled Jacobian of the node's elements, and a move of the node changes moving_min but leaves
/// fixed_floor as it is (optimize leaves the floor out of its line search on that account).
template <int D>
void check_star_split(const Index<D>& extents, std::mt19937& rng) {
  std::uniform_real_distribution<double> jiggle(-0.15, 0.15);
  const auto grid = std::make_shared<const StructuredGrid<D>>(extents);
  Mesh<D> mesh(grid);
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    mesh.move_physical(n, mesh.x(n) + Point<D>::NullaryExpr([&](Eigen::Index) { return jiggle(rng); }));
  SmoothingProblem<D> p = smoothing_problem(mesh, SmoothScope::All);
  for (NodeId n = 0; n < p.node_count(); ++n) {
    const NodeStar<D> star(p, n);
    double all = std::numeric_limits<double>::infinity();
    for (ElementId e : p.elements_of(n)) all = std::min(all, scaled_jacobian<D>(p.corners(e)));
    CAPTURE(n);
    CHECK(std::min(star.fixed_floor(p), star.moving_min(p)) == all);
    const double floor = star.fixed_floor(p), moving = star.moving_min(p);
    const Point<D> old = p.x[n];
    p.x[n] = old + Point<D>::Constant(0.1);
    CHECK(star.fixed_floor(p) == floor);
    CHECK(star.moving_min(p) != moving);
    p.x[n] = old;
  }
}

}  // namespace

TEST_CASE("node star: its fixed floor and its moving corners make up the node's elements, 2D and 3D") {
  std::mt19937 rng(15);
  check_star_split<2>({3, 3}, rng);
  check_star_split<3>({3, 3, 3}, rng);
}

namespace {
/// On a jiggled grid, at every node moved to 10 random points (one star per node, as a sweep's turn has): the
/// scaled determinants for_each_moving_scaled gives, from the lengths it keeps, are scaled_determinant's of
/// for_each_moving's matrices, bit for bit; returns how many differ.
template <int D>
int scaled_star_differences(const Index<D>& extents, std::mt19937& rng) {
  std::uniform_real_distribution<double> jiggle(-0.15, 0.15), move(-0.5, 0.5);
  const auto grid = std::make_shared<const StructuredGrid<D>>(extents);
  Mesh<D> mesh(grid);
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    mesh.move_physical(n, mesh.x(n) + Point<D>::NullaryExpr([&](Eigen::Index) { return jiggle(rng); }));
  SmoothingProblem<D> p = smoothing_problem(mesh, SmoothScope::All);
  int differ = 0, compared = 0;
  for (NodeId n = 0; n < p.node_count(); ++n) {
    const NodeStar<D> star(p, n);
    const Point<D> old = p.x[n];
    for (int t = 0; t < 10; ++t) {
      p.x[n] = old + Point<D>::NullaryExpr([&](Eigen::Index) { return move(rng); });
      std::vector<double> plain, scaled;
      star.for_each_moving(p, [&](const Eigen::Matrix<double, D, D>& a) {
        plain.push_back(scaled_determinant<D>(a));
        return true;
      });
      star.for_each_moving_scaled(p, [&](const Eigen::Matrix<double, D, D>& a, double q) {
        scaled.push_back(q);
        return q == scaled_determinant<D>(a) || (std::isnan(q) && std::isnan(scaled_determinant<D>(a)));
      });
      compared += static_cast<int>(plain.size());
      differ += plain.size() != scaled.size();
      for (std::size_t i = 0; i < std::min(plain.size(), scaled.size()); ++i)
        differ += !(plain[i] == scaled[i] || (std::isnan(plain[i]) && std::isnan(scaled[i])));
    }
    p.x[n] = old;
  }
  REQUIRE(compared > 0);
  return differ;
}
}  // namespace

TEST_CASE("node star: the scaled determinants from its kept edge lengths are scaled_determinant's, bit for bit") {
  std::mt19937 rng(16);
  CHECK(scaled_star_differences<2>({3, 3}, rng) == 0);
  CHECK(scaled_star_differences<3>({3, 3, 3}, rng) == 0);
}

TEST_CASE("settled nodes: a move unsettles every node of the mover's elements and no other") {
  // A 4 x 3 grid of quads: settle every node, move one interior node, and only the nodes of its four quads are
  // looked at again.
  const auto grid = std::make_shared<const StructuredGrid<2>>(Index<2>{4, 3});
  Mesh<2> mesh(grid);
  const SmoothingProblem<2> p = smoothing_problem(mesh, SmoothScope::All);
  SettledNodes<2> settled(p);
  for (NodeId n = 0; n < p.node_count(); ++n) {
    CHECK_FALSE(settled.settled(n));
    settled.settle(n);
  }
  const NodeId mover = static_cast<NodeId>(grid->node_id({1, 1}));
  settled.moved(mover);
  int unsettled = 0;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 3; ++j) {
      const NodeId n = static_cast<NodeId>(grid->node_id({i, j}));
      CAPTURE(i);
      CAPTURE(j);
      const bool near = i <= 2 && j <= 2;  // the nodes of the quads at (1, 1)
      CHECK(settled.settled(n) == !near);
      unsettled += !settled.settled(n);
    }
  CHECK(unsettled == 9);
}
