// Property: `pillowref check`'s library (check/external/) passes every mesh
// the refinement makes, as placed or smoothed, on random regions of random
// grids (uniform, graded, warped): the geometric checks agree with the
// refinement's own claims (C1, C2, C4, C5, C6 and S1), without its
// bookkeeping.
#include <doctest/doctest.h>

#include "common/check/external/mesh_check.hpp"
#include "common/kernel/two_refinement.hpp"
#include "common/smooth/smooth.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {
/// The mesh as a file reader would give it: positions, corners in internal order, ids = positions.
template <int D>
io::ReadMesh as_read(const Mesh<D>& mesh) {
  io::ReadMesh m;
  m.dimension = D;
  for (NodeId n = 0; n < mesh.node_count(); ++n) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int d = 0; d < D; ++d) p[d] = mesh.x(n)[d];
    m.points.push_back(p);
    m.node_ids.push_back(n);
  }
  for (ElementId e = 0; e < mesh.element_count(); ++e) {
    m.cells.emplace_back(mesh.element(e).begin(), mesh.element(e).end());
    m.cell_ids.push_back(e);
  }
  return m;
}

template <int D>
void external_check_passes(const RegionCase<D>& region) {
  RC_TAG(pillow_test::to_string(region.warp));
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  SmoothOptions so;
  so.method = *rc::gen::element(SmoothMethod::None, SmoothMethod::Laplace, SmoothMethod::Optimize).as("smoother");
  so.scope = *rc::gen::element(SmoothScope::Created, SmoothScope::All).as("scope");
  so.iterations = *rc::gen::inRange(1, 6).as("sweeps");
  RC_TAG(std::string(to_string(so.method)));
  const auto grid = region.grid();
  const auto zone = region.zone();
  auto r = two_refine(grid, zone, opt);
  if (so.method != SmoothMethod::None) smooth(r.mesh, so);
  const check::MeshCheckReport rep = check::check_mesh<D>(
      as_read(r.mesh), "refined", check::original_from_grid<D>(grid, &zone), check::MeshCheckOptions{});
  if (!rep.ok())
    RC_FAIL(std::string(check::violation_name(rep.violations.front().kind)) + ": " + rep.violations.front().message +
            " (" + std::to_string(rep.violations.size()) + " violations)");
  RC_ASSERT(rep.selected_cells > 0);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D pillowref check passes every refinement", (const RegionCase<2>& r)) {
  external_check_passes(r);
}
RC_DOCTEST_PROP("property: 3D pillowref check passes every refinement", (const RegionCase<3>& r)) {
  external_check_passes(r);
}
