#pragma once
/// @file smoothing.hpp
/// Claim S1 (issue 4): smoothing kept the mesh valid and the domain exact.
/// Checked against the positions before smoothing, from the node parameters
/// (which smoothing leaves alone) rather than from the smoother's own
/// bookkeeping:
///  - a node on one boundary plane kept its coordinate on that plane's axis;
///    a node on two or more (a boundary edge or corner) did not move at all;
///  - the total physical measure is unchanged (relative 1e-9);
///  - no element has more
///    non-positive corners than before, and when every corner was positive
///    before, every corner is positive after and the minimum scaled
///    Jacobian did not go down (on a tangled input the untangler may trade
///    one negative corner for others).

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "../mesh.hpp"
#include "../quality/element_quality.hpp"
#include "../quality/measure.hpp"
#include "report.hpp"

namespace pillow::check {

/// @param before  physical positions before smoothing, per node of `mesh`.
template <int D>
Report smoothing_preserved(const std::vector<Point<D>>& before, const Mesh<D>& mesh) {
  Report r;
  r.claim = "S1-smoothing-kept-domain-and-quality";
  const auto& grid = mesh.grid();
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    int planes = 0;
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side)
        if (grid.on_boundary(mesh.param(n), a, side)) {
          ++planes;
          if (mesh.x(n)[a] != before[n][a]) r.fail("boundary node " + std::to_string(n) + " left its boundary plane on axis " + std::to_string(a + 1));
        }
    if (planes >= 2 && mesh.x(n) != before[n]) r.fail("node " + std::to_string(n) + " on a boundary edge or corner moved");
  }
  auto corners_before = [&](ElementId e) {
    CornerPoints<D> x0;
    for (int c = 0; c < Cube<D>::corners; ++c) x0[c] = before[mesh.element(e)[c]];
    return x0;
  };
  bool valid_before = true;
  for (ElementId e = 0; e < mesh.element_count() && valid_before; ++e) valid_before = nonpositive_corners<D>(corners_before(e)) == 0;
  double measure_before = 0, measure_after = 0, sj_before = 2, sj_after = 2;
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    const CornerPoints<D> x0 = corners_before(e);
    const CornerPoints<D> x1 = corner_points(mesh, e);
    measure_before += element_measure<D>(x0);
    measure_after += element_measure<D>(x1);
    sj_before = std::min(sj_before, scaled_jacobian<D>(x0));
    sj_after = std::min(sj_after, scaled_jacobian<D>(x1));
    if (nonpositive_corners<D>(x1) > nonpositive_corners<D>(x0) || (valid_before && nonpositive_corners<D>(x1) > 0)) r.fail("smoothing inverted a corner of element " + std::to_string(e));
  }
  if (std::abs(measure_after - measure_before) > 1e-9 * std::abs(measure_before))
    r.fail("the total measure changed from " + std::to_string(measure_before) + " to " + std::to_string(measure_after));
  if (valid_before && sj_after < sj_before) {
    std::ostringstream o;
    o << std::setprecision(17) << "the minimum scaled Jacobian went down from " << sj_before << " to " << sj_after;
    r.fail(o.str());
  }
  return r;
}

}  // namespace pillow::check
