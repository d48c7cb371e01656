// SPEC §2's "these rules" column, reproduced exactly, with every Ω_URZ cell
// replaced by 8 hexes, a conformal result and positive Jacobians. The
// expected numbers are SPEC.md's (an independent prototype's), typed in
// src3d/table_3_1.cpp's reference table.
#include <doctest/doctest.h>

#include "common/app/summary.hpp"
#include "src3d/table_3_1.hpp"
#include "src3d/table_3_1_shapes.hpp"
#include "common/quality/element_quality.hpp"
#include "common/smooth/smooth.hpp"
#include "support/mesh_measures.hpp"

using namespace pillow;
using namespace pillow_test;

TEST_CASE("Table 3-1: the SPEC §2 counts for A-D on the five shapes") {
  const auto shapes = table_3_1_shapes();
  const auto& ref = table_3_1_reference();
  REQUIRE(shapes.size() == ref.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const StructuredGrid<3> grid(shapes[k].grid);
    const auto zone = shapes[k].zone();
    CHECK(zone.size() == ref[k].selected);
    for (int a = 0; a < 4; ++a) {
      const auto alt = static_cast<Alternative>(a);
      // SPEC §2: A on the tripod and the even chopped corner holds with the saddle repair off.
      const bool repair = !(alt == Alternative::A && (ref[k].shape == "tripod" || ref[k].shape == "chopped-even"));
      RefinementOptions opt;
      opt.alternative = alt;
      opt.saddle_repair = repair;
      const Summary s = summarize(two_refine(grid, zone, opt), zone, alt);
      CAPTURE(ref[k].shape);
      const std::string alternative(1, to_char(alt));
      CAPTURE(alternative);
      CHECK(s.tz_increase == ref[k].spec_increase[a]);
      CHECK(s.urz_elements == 8 * ref[k].selected);
      CHECK(s.urz_cells_not_refined == 0);
      CHECK(s.conformal);
      if (repair) {
        CHECK(s.nonpositive_corners == 0);
        CHECK(s.min_scaled_jacobian > 0);
      }
    }
  }
}

TEST_CASE("Table 3-1: with the saddle repair on, every alternative is valid on every shape") {
  for (const auto& shape : table_3_1_shapes()) {
    const StructuredGrid<3> grid(shape.grid);
    const auto zone = shape.zone();
    for (int a = 0; a < 4; ++a) {
      RefinementOptions opt;
      opt.alternative = static_cast<Alternative>(a);
      const Summary s = summarize(two_refine(grid, zone, opt), zone, opt.alternative);
      CAPTURE(shape.name);
      const std::string alternative(1, to_char(opt.alternative));
      CAPTURE(alternative);
      CHECK(s.nonpositive_corners == 0);
      CHECK(s.min_scaled_jacobian > 0);
      CHECK(s.residual_saddles == 0);
      CHECK(s.conformal);
    }
  }
}

// Issue 4's targets, from the figures typed in table_3_1_reference() (thesis
// Table 3-1): Alternative D after the default smoothing beats the thesis's
// after-smoothing value and Cubit's 3-refinement on every shape, and reaches
// 0.5 on the cube and the stair; before smoothing B and D beat the thesis's
// before-smoothing value.
TEST_CASE("Table 3-1 quality targets of issue 4") {
  const auto& ref = table_3_1_reference();
  const auto shapes = table_3_1_shapes();
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const StructuredGrid<3> grid(shapes[k].grid);
    const auto zone = shapes[k].zone();
    CAPTURE(shapes[k].name);
    for (Alternative alt : {Alternative::B, Alternative::D}) {
      RefinementOptions opt;
      opt.alternative = alt;
      auto r = two_refine(grid, zone, opt);
      const int a = static_cast<int>(alt);
      const double before = min_sj(r.mesh);
      CHECK(before > ref[k].thesis_min_sj_before[a]);  // B on the tripod: 0.4596 against 0.3919 since step 6
      if (alt != Alternative::D) continue;
      SmoothOptions o;  // the default: optimize
      o.scope = SmoothScope::All;
      smooth(r.mesh, o);
      const double after = min_sj(r.mesh);
      CHECK(after > ref[k].thesis_min_sj_after[a]);
      CHECK(after > ref[k].three_refinement_after);
      if (shapes[k].name == "cube" || shapes[k].name == "stair") CHECK(after >= 0.5);
    }
  }
}

TEST_CASE(
    "Table 3-1: placement's final repair (step 5) and patches (step 6) lower no minimum on any shape or alternative") {
  // repair_keeps_lowest: each move of step 5 keeps every corner moving with the
  // node at its start's lowest, so neither the mesh's lowest scaled corner
  // Jacobian nor Verdict's (with the hex centre) can fall. Without that floor
  // the even chopped corner under B fell from 0.4017 to 0.4000. Step 6 keeps
  // each patch's lowest (placement_patch.hpp).
  int lifted = 0, patched = 0;
  for (const auto& shape : table_3_1_shapes()) {
    const StructuredGrid<3> grid(shape.grid);
    const auto zone = shape.zone();
    for (int a = 0; a < 4; ++a) {
      RefinementOptions on, repaired, off;
      on.alternative = repaired.alternative = off.alternative = static_cast<Alternative>(a);
      repaired.placement.final_patches = false;
      off.placement.final_repair = false;
      const Mesh<3> with = two_refine(grid, zone, on).mesh, step5 = two_refine(grid, zone, repaired).mesh,
                    without = two_refine(grid, zone, off).mesh;
      CAPTURE(shape.name);
      const std::string alternative(1, to_char(on.alternative));
      CAPTURE(alternative);
      CHECK(min_sj(step5) >= min_sj(without));
      CHECK(min_verdict_sj(step5) >= min_verdict_sj(without));
      CHECK(shortest_edge(step5) >= shortest_edge(without));
      CHECK(min_sj(with) >= min_sj(step5));
      CHECK(min_verdict_sj(with) >= min_verdict_sj(step5));
      CHECK(shortest_edge(with) >= shortest_edge(step5));
      lifted += min_sj(step5) > min_sj(without) + 1e-3;
      patched += min_sj(with) > min_sj(step5) + 1e-3;
    }
  }
  CHECK(lifted >= 3);   // measured: 3 of 20 rise by more than 0.001 (even chopped D 0.4649 -> 0.4918)
  CHECK(patched >= 3);  // measured: 8 of 20 (the tripod's B 0.3951 -> 0.4596)
}
