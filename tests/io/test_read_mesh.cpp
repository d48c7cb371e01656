// io/read_mesh.hpp: a read mesh with a node that is not a number is refused by the commands that measure.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "common/app/memory_budget.hpp"
#include "common/app/selection_spec.hpp"
#include "common/check/input_grid.hpp"
#include "common/io/mesh_writer.hpp"
#include "common/io/output_file.hpp"
#include "common/io/printable.hpp"
#include "common/kernel/memory_estimate.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;
namespace fs = std::filesystem;
namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pillowref-test-reliability-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
std::size_t entries(const fs::path& d) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}
void spit(const fs::path& p, const std::string& s) {
  std::ofstream o(p, std::ios::binary);
  o << s;
}

}  // namespace

TEST_CASE("a read mesh with a non-finite node is refused, naming the node") {
  // A read mesh with a NaN node: the commands that measure refuse it, naming the node.
  io::ReadMesh m;
  m.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(std::nan(""), 0, 0)};
  m.node_ids = {1, 2};
  CHECK_THROWS_WITH(io::require_finite_points(m, "m.vtk"),
                    doctest::Contains("m.vtk: node 2 has coordinate nan, not a finite number"));
}
