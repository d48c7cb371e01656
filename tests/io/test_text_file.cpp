// io/text_file.hpp: readers refuse special files, oversized files and wrong
// first bytes before reading.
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

TEST_CASE("readers refuse special files, oversized files and wrong first bytes before reading") {
  const fs::path d = fresh_dir("readers");
  REQUIRE(::mkfifo((d / "pipe.vtk").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(io::read_mesh((d / "pipe.vtk").string()), doctest::Contains("is a FIFO, not a regular file"));
  CHECK_THROWS_WITH(io::read_mesh("/dev/null.vtk"), doctest::Contains("cannot open"));
  spit(d / "zeros.vtk", std::string(1 << 20, '\0'));
  CHECK_THROWS_WITH(io::read_mesh((d / "zeros.vtk").string()), doctest::Contains("not a legacy VTK file"));
  spit(d / "zeros.vtu", std::string(1 << 17, '\0'));
  CHECK_THROWS_WITH(io::read_mesh((d / "zeros.vtu").string()), doctest::Contains("no <VTKFile>"));
  spit(d / "text.msh", "hello\n");
  CHECK_THROWS_WITH(io::read_mesh((d / "text.msh").string()), doctest::Contains("does not start with $MeshFormat"));
  io::ReadOptions small;
  small.max_bytes = 1000;
  spit(d / "big.vtk", "# vtk DataFile Version 4.2\n" + std::string(5000, ' '));
  CHECK_THROWS_WITH(io::read_mesh((d / "big.vtk").string(), small), doctest::Contains("--max-memory"));
  // Explicitly allowed: a FIFO is read to its end.
  spit(d / "good.vtk",
       "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0 1 0 0 0 1 0 1 1 "
       "0\nCELLS 1 5\n4 0 1 3 2\nCELL_TYPES 1\n9\n");
  REQUIRE(::mkfifo((d / "fed.vtk").c_str(), 0600) == 0);
  const pid_t child = ::fork();
  if (child == 0) {
    spit(d / "fed.vtk", contents(d / "good.vtk"));
    ::_exit(0);
  }
  io::ReadOptions special;
  special.allow_special_files = true;
  CHECK(io::read_mesh((d / "fed.vtk").string(), special).cells.size() == 1);
  ::waitpid(child, nullptr, 0);
}
