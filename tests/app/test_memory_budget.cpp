// app/memory_budget.hpp: memory sizes, limits and the phase of an allocation failure.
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

TEST_CASE("memory sizes and the estimate of a refinement") {
  CHECK(app::parse_memory_size("4G", "--max-memory") == (std::uint64_t{4} << 30));
  CHECK(app::parse_memory_size("512MiB", "--max-memory") == (std::uint64_t{512} << 20));
  CHECK(app::parse_memory_size("1.5g", "--max-memory") == (std::uint64_t{3} << 29));
  CHECK(app::parse_memory_size("2000", "--max-memory") == 2000);
  CHECK_THROWS_WITH(app::parse_memory_size("lots", "--max-memory"),
                    doctest::Contains("--max-memory lots: expected a size"));
  CHECK_THROWS_WITH(app::parse_memory_size("-1G", "--max-memory"), doctest::Contains("expected a size"));
  CHECK(app::format_bytes(3u << 30) == "3.0 GiB");
  CHECK(app::available_memory() > 0);
  app::MemoryLimit limit;
  limit.bytes = 1000;
  limit.given = true;
  CHECK_THROWS_WITH(app::require_memory("refine of 8 cells", 5000, limit),
                    doctest::Contains("refine of 8 cells needs about 4.9 KiB, more than --max-memory 1000 bytes"));
  CHECK_NOTHROW(app::require_memory("refine", 500, limit));
  CHECK_THROWS_WITH(app::in_phase("smoothing", []() -> int { throw std::bad_alloc(); }),
                    doctest::Contains("out of memory while smoothing"));
}
