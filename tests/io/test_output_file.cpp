// io/output_file.hpp: outputs whole or absent (issue 12). The process-level
// faults (kill -9, full disks, concurrent runs) are in tests/fault/.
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

TEST_CASE("OutputFile: nothing at the path until committed, nothing left when dropped") {
  const fs::path d = fresh_dir("output");
  {
    io::OutputFile f((d / "a.txt").string());
    f.stream() << "half of it";
    CHECK(entries(d) == 0);  // the temporary has no name (or is hidden and removed below)
  }
  CHECK(entries(d) == 0);
  io::OutputFile f((d / "a.txt").string());
  f.stream() << "all of it";
  io::commit_together({&f});
  CHECK(contents(d / "a.txt") == "all of it");
  CHECK(entries(d) == 1);
}

TEST_CASE("OutputFile: a set is committed together or not at all") {
  const fs::path d = fresh_dir("set");
  spit(d / "kept.txt", "old");
  io::OutputFile a((d / "a.txt").string()), b((d / "b.txt").string());
  a.stream() << "A";
  b.stream() << "B";
  io::commit_together({&a, &b});
  CHECK(contents(d / "a.txt") == "A");
  CHECK(contents(d / "b.txt") == "B");
  // The second file's directory disappears after both were written: the first is retracted.
  fs::create_directories(d / "sub");
  io::OutputFile c((d / "c.txt").string()), e((d / "sub" / "e.txt").string());
  c.stream() << "C";
  e.stream() << "E";
  fs::remove_all(d / "sub");
  CHECK_THROWS_WITH(io::commit_together({&c, &e}), doctest::Contains("e.txt"));
  CHECK_FALSE(fs::exists(d / "c.txt"));
  CHECK(contents(d / "kept.txt") == "old");
}

TEST_CASE("OutputFile: targets that are not regular files") {
  const fs::path d = fresh_dir("targets");
  fs::create_directories(d / "dir.vtu");
  CHECK_THROWS_WITH(io::OutputFile((d / "dir.vtu").string()), doctest::Contains("exists and is a directory"));
  REQUIRE(::mkfifo((d / "fifo.vtu").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(io::OutputFile((d / "fifo.vtu").string()), doctest::Contains("is a FIFO"));
  CHECK_THROWS_WITH(io::OutputFile((d / "missing" / "x.vtu").string()), doctest::Contains("cannot write in directory"));
  // A symlink is written through: the link stays, its target gets the contents.
  spit(d / "real.txt", "old");
  ::chmod((d / "real.txt").c_str(), 0640);
  fs::create_symlink("real.txt", d / "link.txt");
  io::write_file_atomically((d / "link.txt").string(), "new");
  CHECK(fs::is_symlink(d / "link.txt"));
  CHECK(contents(d / "real.txt") == "new");
  CHECK((fs::status(d / "real.txt").permissions() & fs::perms::all) ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
}

TEST_CASE("OutputFile: a named temporary for a library that writes by name") {
  const fs::path d = fresh_dir("named");
  io::OutputFile f((d / "x.exo").string(), io::OutputFile::Temporary::Named);
  const std::string tmp = f.temporary_path();
  CHECK(fs::path(tmp).parent_path() == d);
  CHECK(fs::path(tmp).filename().string().rfind(".x.exo.pillowref-", 0) == 0);
  spit(tmp, "by name");
  io::commit_together({&f});
  CHECK(contents(d / "x.exo") == "by name");
  CHECK(entries(d) == 1);
}
