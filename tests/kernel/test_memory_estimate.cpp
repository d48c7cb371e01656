// kernel/memory_estimate.hpp: the cells a transition zone can reach.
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

TEST_CASE("halo cells: the cells within two of the selection, clipped by the domain") {
  // Halo: the cells within two of a single selected interior cell (5^3 - 1),
  // clipped by the domain at a corner (3^3 - 1).
  UniformRefinementZone<3> z({10, 10, 10});
  z.set({5, 5, 5}, true);
  CHECK(halo_cells(z, 2) == 124);
  UniformRefinementZone<3> corner({10, 10, 10});
  corner.set({0, 0, 0}, true);
  CHECK(halo_cells(corner, 2) == 26);
}
