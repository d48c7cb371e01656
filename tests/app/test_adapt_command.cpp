// app/adapt_command.hpp: the cells a surface cuts, the widening per level, adapt on a
// circle, a sphere and an STL cube written here.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "common/app/adapt_command.hpp"
#include "common/io/mesh_reader.hpp"
#include "support/scratch_files.hpp"

using namespace pillow;

namespace adapt_command_test {

/// The axis-aligned cube [lo, hi]^3 as an ASCII STL file, outward triangles.
void write_cube_stl(const std::filesystem::path& p, double lo, double hi) {
  std::ofstream o(p);
  auto v = [&](int c) {
    return std::array<double, 3>{c & 1 ? hi : lo, c & 2 ? hi : lo, c & 4 ? hi : lo};
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  o << "solid cube\n";
  for (const auto& q : quads)
    for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      o << "facet normal 0 0 0\nouter loop\n";
      for (int c : t) o << "vertex " << v(c)[0] << " " << v(c)[1] << " " << v(c)[2] << "\n";
      o << "endloop\nendfacet\n";
    }
  o << "endsolid cube\n";
}

/// Elements of a written uniform-grid mesh per fine cell of size 1/scale, by centroid.
std::map<std::array<int, 3>, int> per_cell(const io::ReadMesh& m, int scale) {
  std::map<std::array<int, 3>, int> n;
  for (const auto& cell : m.cells) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto v : cell) c += m.points[static_cast<std::size_t>(v)] / static_cast<double>(cell.size());
    ++n[{static_cast<int>(std::floor(c.x() * scale)), static_cast<int>(std::floor(c.y() * scale)),
         static_cast<int>(std::floor(c.z() * scale))}];
  }
  return n;
}

}  // namespace adapt_command_test

TEST_CASE("adapt widening: the finest level 0, each coarser one half of the next's plus the margin") {
  CHECK(app::adapt_widening(1, 4) == std::vector<int>{0});
  CHECK(app::adapt_widening(2, 4) == std::vector<int>{2, 0});
  CHECK(app::adapt_widening(3, 4) == std::vector<int>{3, 2, 0});
  CHECK(app::adapt_widening(3, 3) == std::vector<int>{3, 2, 0});
}

TEST_CASE("surface cells and dilation: a circle's ring of cells") {
  const StructuredGrid<2> grid({10, 10});
  geometry::Solid circle;
  circle.add(geometry::Sphere{{5, 5, 0}, 3});
  const UniformRefinementZone<2> ring = app::surface_cells<2>(grid, circle, nullptr);
  CHECK(ring.contains(Index<2>{7, 4}));   // x = 8 crosses it
  CHECK_FALSE(ring.contains(Index<2>{4, 4}));  // the centre cell
  CHECK_FALSE(ring.contains(Index<2>{0, 0}));
  const UniformRefinementZone<2> wide = app::dilated<2>(ring, 1);
  CHECK(wide.size() > ring.size());
  for (std::int64_t c : ring.cells()) CHECK(wide.contains(c));
}

TEST_CASE("adapt an STL cube: every level-2 cell at its faces holds 8 elements, conformal and positive") {
  const auto dir = pillow_test::fresh_dir("adapt-stl");
  adapt_command_test::write_cube_stl(dir / "cube.stl", 4, 12);
  app::AdaptRequest q;
  q.base.grid = {16, 16, 16};
  q.base.smooth = SmoothMethod::None;
  q.base.output = (dir / "cube.vtu").string();
  q.base.summary = (dir / "cube.json").string();
  q.base.quiet = true;
  q.geometry = {(dir / "cube.stl").string()};
  q.levels = 2;
  std::ostringstream out, err;
  REQUIRE(app::run_adapt<3>(q, out, err) == 0);
  const io::ReadMesh m = io::read_mesh(q.base.output);
  const auto n = adapt_command_test::per_cell(m, 2);
  // The half-cells of level 2 on either side of each face of the cube, over the face's extent.
  int faces_cells = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int plane : {8, 24})  // 2 x 4 and 2 x 12
      for (int side : {-1, 0})
        for (int a = 8; a < 24; ++a)
          for (int b = 8; b < 24; ++b) {
            std::array<int, 3> c{};
            c[axis] = plane + side;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            const auto it = n.find(c);
            CHECK(it != n.end());
            if (it != n.end()) CHECK(it->second == 8);
            ++faces_cells;
          }
  CHECK(faces_cells == 3072);
  const std::string json = pillow_test::contents(q.base.summary);
  CHECK(json.find("\"holds\": false") == std::string::npos);
  CHECK(json.find("\"pillowref-check\"") != std::string::npos);
  // --keep inside: only elements whose centroid is inside, still conformal and positive.
  q.keep_inside = true;
  q.base.output = (dir / "solid.vtu").string();
  q.base.summary = (dir / "solid.json").string();
  REQUIRE(app::run_adapt<3>(q, out, err) == 0);
  const io::ReadMesh solid = io::read_mesh(q.base.output);
  CHECK(solid.cells.size() < m.cells.size());
  for (const auto& cell : solid.cells) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (auto v : cell) c += solid.points[static_cast<std::size_t>(v)] / 8.0;
    CHECK((c.array() > 4).all());
    CHECK((c.array() < 12).all());
  }
  CHECK(pillow_test::contents(q.base.summary).find("\"kept_elements\"") != std::string::npos);
}

TEST_CASE("adapt a circle in 2D over three levels: every claim, 2^l per direction at the circle") {
  const auto dir = pillow_test::fresh_dir("adapt-circle");
  app::AdaptRequest q;
  q.base.grid = {24, 24};
  q.base.output = (dir / "c.vtu").string();
  q.base.summary = (dir / "c.json").string();
  q.base.quiet = true;
  q.geometry = {"circle:12,12,7"};
  q.levels = 3;
  std::ostringstream out, err;
  REQUIRE(app::run_adapt<2>(q, out, err) == 0);
  const std::string json = pillow_test::contents(q.base.summary);
  CHECK(json.find("\"holds\": false") == std::string::npos);
  CHECK(json.find("\"level\": 3") != std::string::npos);
  const io::ReadMesh m = io::read_mesh(q.base.output);
  REQUIRE(m.cell_data.count("level"));
  double deepest = 0;
  for (double l : m.cell_data.at("level")) deepest = std::max(deepest, l);
  CHECK(deepest == 3);
  // A cell of size 1/4 the circle passes through, at (19, 12): 4 elements.
  const auto n = adapt_command_test::per_cell(m, 4);
  CHECK(n.at({4 * 19, 4 * 12, 0}) == 4);
}

TEST_CASE("adapt: refusals") {
  app::AdaptRequest q;
  q.base.grid = {8, 8};
  std::ostringstream out, err;
  CHECK_THROWS_WITH(app::run_adapt<2>(q, out, err), doctest::Contains("give --geometry"));
  q.geometry = {"circle:100,100,1"};
  CHECK_THROWS_WITH(app::run_adapt<2>(q, out, err), doctest::Contains("passes through no cell"));
  q.geometry = {"circle:4,4,2"};
  q.levels = 9;
  CHECK_THROWS_WITH(app::run_adapt<2>(q, out, err), doctest::Contains("--levels 9: 1 to 6"));
}
