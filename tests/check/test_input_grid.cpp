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
#include "support/scratch_files.hpp"

using namespace pillow;
using namespace pillow_test;
namespace fs = std::filesystem;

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
