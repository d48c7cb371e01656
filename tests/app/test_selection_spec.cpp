// app/selection_spec.hpp: node files, cell files and selection specs; every
// refusal one printable line naming the file and line.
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

TEST_CASE("node coordinates that are not finite or would overflow the Jacobians are refused") {
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1 0\nnan 1\n1 1\n", 4),
                    doctest::Contains("n.txt:3: coordinate 'nan' is not a finite number"));
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1e300 0\n0 1\n1 1\n", 4),
                    doctest::Contains("n.txt:2: coordinate '1e300' is beyond"));
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1 0\n0 1\n1 1\n2 2\n", 4),
                    doctest::Contains("n.txt:5: the grid has 4 nodes but the file gives more"));
  CHECK(app::parse_node_text<2>("n.txt", "0 0 # origin\n1 0\n\n0 1\n1 1\n", 4).size() == 4);
}

TEST_CASE("fuzzing findings: the command line's parsers quote what they were given as one printable line") {
  // scripts/fuzz.sh, fuzz_selection: "--max-memory sphere\x01..." was echoed with its control bytes.
  const std::string raw = std::string("sphere\x01\x00\x7f\xfc\xcb", 11);
  auto printable_message = [](auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      for (unsigned char c : std::string(e.what()))
        if (c < 0x20 || c == 0x7f) return false;
      return true;
    }
    return false;  // it had to throw
  };
  CHECK(printable_message([&] { app::parse_memory_size(raw, "--max-memory"); }));
  CHECK(printable_message([&] { app::parse_grid_extents("12x\x1b[2J" + raw); }));
  const StructuredGrid<3> grid({4, 4, 4});
  UniformRefinementZone<3> zone(grid.extents());
  CHECK(printable_message([&] { app::apply_selection<3>("box:0:1,\n0:1,0:1" + raw, true, grid, zone); }));
  CHECK(printable_message([&] { app::apply_selection<3>(raw + ":0", false, grid, zone); }));
  CHECK(printable_message([&] { app::apply_cell_text<3>("c.txt", "0 0 \x1b[31m\n", grid, zone); }));
}
