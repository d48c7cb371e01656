#pragma once
/// @file mesh_files.hpp
/// What the io tests share: a scratch folder, a small refinement in 2D and
/// 3D, a round trip through a file, and whole-file read and write.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/io/mesh_reader.hpp"
#include "common/io/mesh_writer.hpp"
#include "common/io/text_file.hpp"
#include "common/kernel/two_refinement.hpp"

namespace pillow_test {
using namespace pillow;



inline std::filesystem::path scratch() {
  const auto d = std::filesystem::temp_directory_path() / "pillowref-test-mesh-io";
  std::filesystem::create_directories(d);
  return d;
}

template <int D>
RefinementResult<D> small_refinement() {
  static const StructuredGrid<D> grid([] {
    Index<D> e{};
    for (int d = 0; d < D; ++d) e[d] = 3 + d;
    return e;
  }());
  UniformRefinementZone<D> z(grid.extents());
  Index<D> lo{}, hi{};
  for (int d = 0; d < D; ++d) {
    lo[d] = 1;
    hi[d] = 2;
  }
  z.set_box(lo, hi, true);
  return two_refine(grid, z, RefinementOptions{});
}

/// Write, read back, and compare with the mesh.
template <int D>
void round_trip(const std::string& name, io::Encoding enc) {
  const auto r = small_refinement<D>();
  const Mesh<D>& mesh = r.mesh;
  UniformRefinementZone<D> z(mesh.grid().extents());
  const io::CellFields fields = io::cell_fields(mesh, z);
  const std::string path = (scratch() / name).string();
  io::write_mesh<D>(path, mesh, fields, enc);
  const io::ReadMesh m = io::read_mesh(path);
  REQUIRE(m.dimension == D);
  REQUIRE(m.points.size() == static_cast<std::size_t>(mesh.node_count()));
  REQUIRE(m.cells.size() == static_cast<std::size_t>(mesh.element_count()));
  CHECK(m.other_cells.empty());
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    for (int d = 0; d < D; ++d) REQUIRE(m.points[static_cast<std::size_t>(n)][d] == mesh.x(n)[d]);
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    for (int c = 0; c < Cube<D>::corners; ++c)
      REQUIRE(m.cells[static_cast<std::size_t>(e)][static_cast<std::size_t>(c)] == mesh.element(e)[c]);
  for (const io::CellField& f : fields) {
    REQUIRE(m.cell_data.count(f.name) == 1);
    for (std::size_t e = 0; e < f.values.size(); ++e) REQUIRE(m.cell_data.at(f.name)[e] == f.values[e]);
  }
}

inline std::string slurp(const std::string& p) { return io::read_whole_file(p, "a test file"); }
inline void spit(const std::string& p, const std::string& s) {
  std::ofstream o(p, std::ios::binary);
  o << s;
}


}  // namespace pillow_test
