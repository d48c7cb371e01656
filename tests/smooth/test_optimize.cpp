// smooth/optimize.hpp: on a grid with a sheared interior node the optimiser
// raises the minimum scaled Jacobian (with either objective) and never lowers it.
#include <doctest/doctest.h>

#include <memory>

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
