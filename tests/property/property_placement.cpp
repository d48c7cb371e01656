// Property tests of node placement's patches (kernel/placement_patch.hpp, step 6): over random regions on every
// kind of grid the generators draw, under every Alternative, the step lowers no minimum and no shortest edge, and
// moves only what placement may move, where it may (support/placement_rules.hpp). Claims C1-C6 of the whole
// refinement, the step included, are property_claims.cpp's.
#include <doctest/doctest.h>

#include <memory>

#include "common/kernel/placement_patch.hpp"
#include "common/kernel/two_refinement.hpp"
#include "support/mesh_measures.hpp"
#include "support/placement_rules.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {

template <int D>
void patches_keep_placement_rules(const RegionCase<D>& region) {
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  opt.placement.final_patches = false;
  RC_TAG(pillow_test::to_string(region.warp));
  const auto grid = std::make_shared<const StructuredGrid<D>>(region.grid());
  const Mesh<D> before = two_refine(grid, region.zone(), opt).mesh;
  Mesh<D> after = before;
  const int lifted = place_worst_patches(after);
  RC_CLASSIFY(pillow_test::min_sj(before) >= kPlacementPatchEnough, "nothing below the step's target");
  RC_CLASSIFY(lifted > 0, "a patch lifted its minimum");
  const std::string broken = pillow_test::placement_patch_violation(before, after);
  if (!broken.empty()) RC_FAIL(broken);
}

}  // namespace

RC_DOCTEST_PROP("property: 2D placement's patches keep placement's rules", (const RegionCase<2>& r)) {
  patches_keep_placement_rules(r);
}
RC_DOCTEST_PROP("property: 3D placement's patches keep placement's rules", (const RegionCase<3>& r)) {
  patches_keep_placement_rules(r);
}
