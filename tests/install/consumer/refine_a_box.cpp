// Refine a 2x2x2 box of a 8x8x8 grid with the installed library, check every
// claim, and check the mesh again as someone else's (the external check).
#include <pillowref/check/claims.hpp>
#include <pillowref/check/external/mesh_check.hpp>

#include <cstdio>

int main() {
  using namespace pillow;
  const auto grid = std::make_shared<const StructuredGrid<3>>(Index<3>{8, 8, 8});
  UniformRefinementZone<3> zone(grid->extents());
  zone.set_box({2, 2, 2}, {4, 4, 4}, true);
  const check::CheckedRefinement<3> r = check::refine_and_check<3>(grid, zone, RefinementOptions{});
  for (const check::Report& rep : r.reports) std::printf("%s %s\n", std::string(check::claim_name(rep.claim)).c_str(), rep.ok ? "holds" : "FAILS");
  io::ReadMesh read;
  read.dimension = 3;
  for (const auto& p : r.result.mesh.points()) read.points.emplace_back(p[0], p[1], p[2]);
  for (NodeId n = 0; n < r.result.mesh.node_count(); ++n) read.node_ids.push_back(n);
  for (ElementId e = 0; e < r.result.mesh.element_count(); ++e) {
    read.cells.emplace_back(r.result.mesh.element(e).begin(), r.result.mesh.element(e).end());
    read.cell_ids.push_back(e);
  }
  const auto domain = check::original_from_grid<3>(*grid, &zone);
  const check::MeshCheckReport external = check::check_mesh<3>(read, "in memory", domain, check::MeshCheckOptions{});
  std::printf("%d elements, external check %s\n", r.result.mesh.element_count(), external.ok() ? "passes" : "FAILS");
  return r.ok() && external.ok() ? 0 : 3;
}
