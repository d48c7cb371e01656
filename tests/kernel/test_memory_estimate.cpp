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
#include "support/scratch_files.hpp"

using namespace pillow;
using namespace pillow_test;
namespace fs = std::filesystem;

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
