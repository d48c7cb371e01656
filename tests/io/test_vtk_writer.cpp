// VTK output: the files hold what the mesh holds, corners go through the
// named permutation (read back and un-permuted they give the internal
// order), and the writers refuse unknown extensions without writing.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/io/mesh_writer.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

namespace {
RefinementResult<3> refined() {
  static const StructuredGrid<3> grid({4, 4, 4});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({0, 0, 0}, {2, 2, 2}, true);
  return two_refine(grid, z, RefinementOptions{});
}
}  // namespace

TEST_CASE("legacy VTK: cells read back through the inverse permutation are the mesh's elements") {
  const auto r = refined();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  z.set_box({0, 0, 0}, {2, 2, 2}, true);
  const std::string text = io::to_legacy_vtk(r.mesh, io::cell_fields(r.mesh, z));
  std::istringstream in(text);
  std::string word;
  while (in >> word && word != "CELLS") {
  }
  long n = 0, size = 0;
  in >> n >> size;
  REQUIRE(n == r.mesh.element_count());
  CHECK(size == n * 9);
  const auto to_internal = format_vertex_of_corner<3>(VertexOrder::Vtk);
  for (ElementId e = 0; e < n; ++e) {
    int k = 0;
    in >> k;
    REQUIRE(k == 8);
    std::array<NodeId, 8> vtk{};
    for (auto& v : vtk) in >> v;
    for (int c = 0; c < 8; ++c) CHECK(vtk[to_internal[c]] == r.mesh.element(e)[c]);
  }
  CHECK(text.find("SCALARS original_cell long 1") != std::string::npos);
  CHECK(text.find("SCALARS scaled_jacobian double 1") != std::string::npos);
}

TEST_CASE("VTU: header counts and the four cell-data arrays") {
  const auto r = refined();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  const std::string text = io::to_vtu(r.mesh, io::cell_fields(r.mesh, z));
  CHECK(text.find("NumberOfPoints=\"" + std::to_string(r.mesh.node_count()) + "\"") != std::string::npos);
  CHECK(text.find("NumberOfCells=\"" + std::to_string(r.mesh.element_count()) + "\"") != std::string::npos);
  for (const char* name : {"original_cell", "in_urz", "created_pass", "scaled_jacobian"})
    CHECK(text.find(std::string("Name=\"") + name + "\"") != std::string::npos);
}

TEST_CASE("an unknown extension is refused and nothing is written") {
  const auto r = refined();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  const auto path = std::filesystem::temp_directory_path() / "pillowref-test-out.xyz";
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(io::write_mesh(path.string(), r.mesh, io::cell_fields(r.mesh, z)),
                    doctest::Contains("unknown output format"));
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("determinism (claim 7): the same input gives byte-identical output") {
  const StructuredGrid<3> grid({7, 6, 5});
  UniformRefinementZone<3> z(grid.extents());
  z.set_box({1, 0, 1}, {5, 3, 5}, true);
  z.set_box({2, 1, 2}, {3, 2, 3}, false);
  RefinementOptions opt;
  const auto a = two_refine(grid, z, opt);
  const auto b = two_refine(grid, z, opt);
  CHECK(io::to_vtu(a.mesh, io::cell_fields(a.mesh, z)) == io::to_vtu(b.mesh, io::cell_fields(b.mesh, z)));
}
