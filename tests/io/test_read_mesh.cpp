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
#include "support/scratch_files.hpp"

using namespace pillow;
using namespace pillow_test;
namespace fs = std::filesystem;

TEST_CASE("a read mesh with a non-finite node is refused, naming the node") {
  // A read mesh with a NaN node: the commands that measure refuse it, naming the node.
  io::ReadMesh m;
  m.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(std::nan(""), 0, 0)};
  m.node_ids = {1, 2};
  CHECK_THROWS_WITH(io::require_finite_points(m, "m.vtk"),
                    doctest::Contains("m.vtk: node 2 has coordinate nan, not a finite number"));
}
