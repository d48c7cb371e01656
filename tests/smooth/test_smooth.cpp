// smooth/smooth.hpp and its smoothers: they never lower the minimum scaled
// Jacobian, never invert an element, keep boundary nodes on their planes
// (fixed on edges and corners), keep original nodes with the "created" scope.
#include <doctest/doctest.h>

#include <memory>

#include "common/check/conformity.hpp"
#include "common/check/jacobian.hpp"
#include "common/check/smoothing.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "src2d/thesis_figures.hpp"
#include "src3d/table_3_1.hpp"
#include "src3d/table_3_1_shapes.hpp"
#include "support/mesh_measures.hpp"
#include "smooth/check_smoother.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("smoothers keep validity, boundary and minimum: 3D corner region and 2D example") {
  // A 3x3x3 region in a grid corner: its transition zone runs along three
  // boundary planes, their edges and the corner.
  const StructuredGrid<3> grid({7, 7, 7});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({0, 0, 0}, {3, 3, 3}, true);
  const auto r3 = two_refine(grid, z, RefinementOptions{});
  for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Optimize})
    for (SmoothScope s : {SmoothScope::Created, SmoothScope::All}) check_smoother(r3.mesh, m, s);

  for (const auto& shape : thesis_figures_2d())
    if (shape.name == "example-2d") {
      const StructuredGrid<2> g2(shape.grid);
      const auto r2 = two_refine(g2, shape.zone(), RefinementOptions{});
      for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Optimize})
        check_smoother(r2.mesh, m, SmoothScope::All);
    }
}

