#pragma once
/// @file smoothing.inl
/// Body of smoothing_preserved() (smoothing.hpp): claim S1.

#include "smoothing.hpp"

namespace pillow::check {

template <int D>
Report smoothing_preserved(const std::vector<Point<D>>& before, const Mesh<D>& mesh) {
  Report r;
  r.claim = Claim::SmoothingKeptDomainAndQuality;
  const auto& grid = mesh.grid();
  bool flat[2 * D];
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) flat[2 * a + side] = flat_side(grid, a, side);
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    int planes = 0;
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(n), a, side)) {
          ++planes;
          // On a flat side: its coordinate kept. On one that is not: on the original faceted side, i.e. the
          // grid's map of its parametric position, which lies on the side.
          auto on_its_side = [&] {
            const Point<D> on_side = grid.map(mesh.param(n));
            return (mesh.x(n) - on_side).norm() <= 1e-12 * on_side.norm();
          };
          const bool kept = flat[2 * a + side] ? mesh.x(n)[a] == before[n][a] : mesh.x(n) == before[n] || on_its_side();
          if (!kept)
            r.fail("boundary node " + std::to_string(n) + " left its boundary " +
                   (flat[2 * a + side] ? "plane" : "side") + " on axis " + std::to_string(a + 1));
        }
    if (planes >= 2 && mesh.x(n) != before[n])
      r.fail("node " + std::to_string(n) + " on a boundary edge or corner moved");
  }
  auto corners_before = [&](ElementId e) {
    CornerPoints<D> x0;
    for (int c = 0; c < Cube<D>::corners; ++c) x0[c] = before[mesh.element(e)[c]];
    return x0;
  };
  bool valid_before = true;
  for (ElementId e = 0; e < mesh.element_count() && valid_before; ++e)
    valid_before = nonpositive_corners<D>(corners_before(e)) == 0;
  double measure_before = 0, measure_after = 0, sj_before = 2, sj_after = 2;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> x0 = corners_before(e);
    const CornerPoints<D> x1 = corner_points(mesh, e);
    measure_before += element_measure<D>(x0);
    measure_after += element_measure<D>(x1);
    sj_before = std::min(sj_before, scaled_jacobian<D>(x0));
    sj_after = std::min(sj_after, scaled_jacobian<D>(x1));
    if (nonpositive_corners<D>(x1) > nonpositive_corners<D>(x0) || (valid_before && nonpositive_corners<D>(x1) > 0))
      r.fail("smoothing inverted a corner of element " + std::to_string(e));
  }
  std::vector<double> shortest(static_cast<std::size_t>(mesh.node_count()), INFINITY);
  auto for_each_edge = [&](auto&& visit) {
    for (ElementId e = 0; e < mesh.element_count(); ++e)
      for (int c = 0; c < Cube<D>::corners; ++c)
        for (int d = 0; d < D; ++d)
          if (!Cube<D>::coordinate(c, d)) visit(e, mesh.element(e)[c], mesh.element(e)[Cube<D>::neighbour(c, d)]);
  };
  for_each_edge([&](ElementId, NodeId a, NodeId b) {
    const double l = (before[a] - before[b]).norm();
    shortest[a] = std::min(shortest[a], l);
    shortest[b] = std::min(shortest[b], l);
  });
  for_each_edge([&](ElementId e, NodeId a, NodeId b) {
    const double floor = kEdgeFloor * std::max(shortest[a], shortest[b]) * (1 - 1e-12);
    if ((mesh.x(a) - mesh.x(b)).norm() < floor)
      r.fail("the edge from node " + std::to_string(a) + " to node " + std::to_string(b) + " of element " +
             std::to_string(e) + " collapsed below half the shortest edge its nodes had");
  });
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> cell = grid_cell_corners(grid, mesh.info(e).cell);
    auto centroid = [&](const CornerPoints<D>& x) {
      Point<D> m = Point<D>::Zero();
      for (const auto& q : x) m += q / static_cast<double>(Cube<D>::corners);
      return m;
    };
    const double tol = 1e-12 * (cell[Cube<D>::corners - 1] - cell[0]).norm();
    if (inside_element<D>(cell, centroid(corners_before(e)), tol, 0.0) &&
        !inside_element<D>(cell, centroid(corner_points(mesh, e)), tol, 0.0))
      r.fail("smoothing moved the centroid of element " + std::to_string(e) + " out of its original " +
             cell_name(grid, mesh.info(e).cell));
  }
  if (std::abs(measure_after - measure_before) > 1e-9 * std::abs(measure_before))
    r.fail("the total measure changed from " + number(measure_before) + " to " + number(measure_after));
  if (valid_before && sj_after < sj_before) {
    std::ostringstream o;
    o << std::setprecision(17) << "the minimum scaled Jacobian went down from " << sj_before << " to " << sj_after;
    r.fail(o.str());
  }
  return r;
}

}  // namespace pillow::check
