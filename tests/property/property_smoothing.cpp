// Property: after any smoother, on random regions of random grids (uniform,
// graded, warped; tests/support/region_generators.hpp), the mesh stays
// conformal, every corner Jacobian stays positive, boundary nodes stay on the
// boundary and the minimum scaled Jacobian does not go down (claim S1); and
// optimize on 2 to 4 threads gives its one-thread mesh bit for bit (C7).
#include <doctest/doctest.h>

#include "common/check/claims.hpp"
#include "common/check/smoothing.hpp"
#include "common/smooth/smooth.hpp"
#include "support/rapidcheck_doctest.hpp"
#include "support/region_generators.hpp"

using namespace pillow;
using pillow_test::RegionCase;

namespace {
template <int D>
void smoothing_keeps_claims(const RegionCase<D>& region) {
  RC_TAG(pillow_test::to_string(region.warp));
  RefinementOptions opt;
  opt.alternative = *rc::gen::element(Alternative::A, Alternative::B, Alternative::C, Alternative::D).as("alternative");
  SmoothOptions so;
  so.method = *rc::gen::element(SmoothMethod::Laplace, SmoothMethod::Optimize).as("smoother");
  so.scope = *rc::gen::element(SmoothScope::Created, SmoothScope::All).as("scope");
  so.objective =
      *rc::gen::element(SmoothObjective::MinScaledJacobian, SmoothObjective::InverseMeanRatio,
                        SmoothObjective::Condition)
           .as("objective");
  so.iterations = *rc::gen::inRange(1, 4).as("sweeps");  // the claims hold after every sweep
  RC_TAG(std::string(to_string(so.method)));
  const auto grid = region.grid();
  auto r = two_refine(grid, region.zone(), opt);
  const check::Report valid_before = check::positive_jacobians(r.mesh);  // C5, claimed with the default options
  if (!valid_before.ok)
    RC_FAIL("before smoothing: " + std::string(check::claim_name(valid_before.claim)) + ": " + valid_before.first);
  const std::vector<Point<D>> before = r.mesh.points();
  Mesh<D> threaded = r.mesh;
  const SmoothReport rep = smooth(r.mesh, so);
  RC_CLASSIFY(rep.moved_nodes > 0, "some node moved");
  for (const check::Report& c :
       {check::conformal(r.mesh), check::positive_jacobians(r.mesh), check::smoothing_preserved(before, r.mesh)})
    if (!c.ok) RC_FAIL(std::string(check::claim_name(c.claim)) + ": " + c.first);
  // C7 across thread counts: optimize's sweeps keep their order wherever two nodes share an element
  // (numerics/conflict_order.hpp), so 2 to 4 threads give the one thread's mesh, bit for bit.
  if (so.method == SmoothMethod::Optimize) {
    so.threads = *rc::gen::inRange(2, 5).as("threads");
    const SmoothReport again = smooth(threaded, so);
    const check::Report same = check::same_mesh(r.mesh, threaded);
    if (!same.ok) RC_FAIL("1 thread against " + std::to_string(so.threads) + ": " + same.first);
    RC_ASSERT(again.moved_nodes == rep.moved_nodes);
  }
}
/// A uniform grid with a few interior nodes pushed by up to 0.9 of a cell
/// (often past a neighbour): the untangler, then the optimiser, must never
/// add an inverted corner to any element, must keep the boundary, and must
/// leave at most as many inverted elements as it found.
template <int D>
void untangling_never_inverts(int) {
  Index<D> ext;
  for (int d = 0; d < D; ++d) ext[d] = *rc::gen::inRange(2, 7).as("extent");
  const StructuredGrid<D> grid(ext);
  Mesh<D> mesh(std::make_shared<const StructuredGrid<D>>(grid));
  const int pushes = *rc::gen::inRange(1, 5).as("nodes pushed");
  for (int k = 0; k < pushes; ++k) {
    Index<D> at;
    for (int d = 0; d < D; ++d) at[d] = *rc::gen::inRange(1, ext[d]).as("interior node index");
    Point<D> push;
    for (int d = 0; d < D; ++d) push[d] = *rc::gen::inRange(-90, 91).as("push, hundredths of a cell") / 100.0;
    const NodeId n = static_cast<NodeId>(grid.node_id(at));
    mesh.move_physical(n, mesh.x(n) + push);
  }
  auto inverted = [&] {
    int k = 0;
    for (ElementId e = 0; e < mesh.element_count(); ++e) k += nonpositive_corners<D>(corner_points(mesh, e)) > 0;
    return k;
  };
  const int tangled = inverted();
  RC_CLASSIFY(tangled > 0, "tangled input");
  const std::vector<Point<D>> before = mesh.points();
  SmoothOptions so;
  so.scope = SmoothScope::All;
  smooth(mesh, so);
  RC_CLASSIFY(tangled > 0 && inverted() == 0, "fully untangled");
  const check::Report s1 = check::smoothing_preserved(before, mesh);
  if (!s1.ok) RC_FAIL(std::string(check::claim_name(s1.claim)) + ": " + s1.first);
  RC_ASSERT(inverted() <= tangled);
}
}  // namespace

RC_DOCTEST_PROP("property: 2D untangling never inverts a valid corner", (int seed)) {
  untangling_never_inverts<2>(seed);
}
RC_DOCTEST_PROP("property: 3D untangling never inverts a valid corner", (int seed)) {
  untangling_never_inverts<3>(seed);
}
RC_DOCTEST_PROP("property: 2D smoothing keeps C2 C5 and S1 on every thread count", (const RegionCase<2>& r)) {
  smoothing_keeps_claims(r);
}
RC_DOCTEST_PROP("property: 3D smoothing keeps C2 C5 and S1 on every thread count", (const RegionCase<3>& r)) {
  smoothing_keeps_claims(r);
}
