// check/input_grid.hpp: a grid whose corner Jacobians overflow or underflow is refused.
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

TEST_CASE("a grid made in code whose spacing overflows or underflows the corner Jacobians is refused") {
  // A grid made in code (no node file): spacing 1e120 overflows the corner Jacobian.
  std::vector<Point<3>> x;
  for (int k = 0; k < 8; ++k) x.push_back(Point<3>(1e120 * (k & 1), 1e120 * (k >> 1 & 1), 1e120 * (k >> 2 & 1)));
  const check::Report r = check::positively_oriented(StructuredGrid<3>({1, 1, 1}, x));
  CHECK_FALSE(r.ok);
  CHECK(r.first.find("overflows") != std::string::npos);
  std::vector<Point<2>> tiny;
  for (int k = 0; k < 4; ++k) tiny.push_back(Point<2>(1e-160 * (k & 1), 1e-160 * (k >> 1)));
  CHECK(check::positively_oriented(StructuredGrid<2>({1, 1}, tiny)).first.find("degenerate") != std::string::npos);
}
