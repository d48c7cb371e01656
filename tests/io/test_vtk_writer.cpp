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

TEST_CASE("binary VTU: raw appended data with 32-bit ids, smaller than ASCII, and zlib smaller still") {
  const auto r = refined();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  z.set_box({0, 0, 0}, {2, 2, 2}, true);
  const auto f = io::cell_fields(r.mesh, z);
  // Coordinates as a curved or smoothed mesh has them (17 significant digits in ASCII), not small halves.
  std::vector<Point<3>> points = r.mesh.points();
  for (Point<3>& x : points) x *= 0.1 * std::acos(-1.0);
  const io::MeshArrays<3> m{points, r.mesh.elements()};
  const std::string ascii = io::to_vtu(m, f), raw = io::to_vtu(m, f, io::Encoding::Binary),
                    zlib = io::to_vtu(m, f, io::Encoding::Zlib);
  CHECK(raw.find("compressor") == std::string::npos);
  CHECK(raw.find("<DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"") != std::string::npos);
  CHECK(raw.find("<DataArray type=\"Int32\" Name=\"original_cell\"") != std::string::npos);
  CHECK(raw.find("<DataArray type=\"Float64\" Name=\"scaled_jacobian\"") != std::string::npos);
  CHECK(zlib.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(ascii.find("<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">") != std::string::npos);
  // raw: 8 points' bytes of header and 24 per node, 32 + 4 + 1 per cell and 3 x 4 + 8 of cell data
  const std::size_t np = r.mesh.node_count(), ne = r.mesh.element_count();
  const std::size_t data = 8 * 8 + 24 * np + (32 + 4 + 1 + 3 * 4 + 8) * ne;
  const std::size_t xml = raw.size() - data;
  CHECK(xml < 2000);
  CHECK(raw.size() < ascii.size());
  CHECK(zlib.size() < raw.size());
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
