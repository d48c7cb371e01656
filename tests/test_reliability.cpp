// Issue 12, the library side: outputs whole or absent (OutputFile,
// commit_together), readers that bound their work (special files, sizes,
// first bytes, size headers), one printable line per message, memory sizes
// and estimates, non-finite and overflowing coordinates. The process-level
// faults (kill -9, full disks, concurrent runs, ulimit) are in
// tests/fault/fault_tests.sh.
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

TEST_CASE("a VTU size header of 2^64 - 1 is read exactly and refused") {
  const fs::path d = fresh_dir("header");
  io::Bytes header;
  io::append_little_endian<std::uint64_t>(header, std::numeric_limits<std::uint64_t>::max());
  const std::string text =
      "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\"><UnstructuredGrid><Piece><Points><DataArray "
      "type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
      io::base64_encode(header) + io::base64_encode(io::Bytes(24, 0)) +
      "</DataArray></Points></Piece></UnstructuredGrid></VTKFile>";
  spit(d / "huge.vtu", text);
  CHECK_THROWS_WITH(io::read_mesh((d / "huge.vtu").string()),
                    doctest::Contains("18446744073709551615 bytes announced, 24 present"));
  unsigned char b[8] = {1, 2, 3, 4, 5, 6, 7, 0x80};
  CHECK(io::decode_unsigned(b, 8, false) == 0x8007060504030201ull);
  CHECK(io::decode_unsigned(b, 4, true) == 0x01020304ull);
}

TEST_CASE("messages are one printable line") {
  CHECK(io::printable("plain text") == "plain text");
  CHECK(io::printable("two\nlines\r\x1b[31m") == "two\\x0alines\\x0d\\x1b[31m");
  CHECK(io::printable("caf\xc3\xa9 \xce\xa9") == "caf\xc3\xa9 \xce\xa9");  // valid UTF-8 is kept
  CHECK(io::printable("\xff\xc3(") == "\\xff\\xc3(");                      // invalid UTF-8 is shown as bytes
  CHECK(io::printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");               // a UTF-16 surrogate is not UTF-8
  CHECK(io::printable(std::string(1000, 'a'), 50) == std::string(50, 'a') + "...");
  CHECK(io::excerpt(std::string("\0\1", 2)) == "'\\x00\\x01'");
  // A reader's message quoting binary bytes.
  const fs::path d = fresh_dir("printable");
  spit(d / "bin.vtk", std::string("# vtk DataFile Version 4.2\nt\n\x01\x02\n\x80\xff", 34));
  try {
    io::read_mesh((d / "bin.vtk").string());
    FAIL("read a broken file");
  } catch (const std::exception& e) {
    const std::string m = e.what();
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find("\\x01\\x02") != std::string::npos);
    for (unsigned char c : m) CHECK((c >= 0x20 && c < 0x7f));
  }
}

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
  // Halo: the cells within two of a single selected interior cell (5^3 - 1),
  // clipped by the domain at a corner (3^3 - 1).
  UniformRefinementZone<3> z({10, 10, 10});
  z.set({5, 5, 5}, true);
  CHECK(halo_cells(z, 2) == 124);
  UniformRefinementZone<3> corner({10, 10, 10});
  corner.set({0, 0, 0}, true);
  CHECK(halo_cells(corner, 2) == 26);
}

TEST_CASE("node coordinates that are not finite or would overflow the Jacobians are refused") {
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1 0\nnan 1\n1 1\n", 4),
                    doctest::Contains("n.txt:3: coordinate 'nan' is not a finite number"));
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1e300 0\n0 1\n1 1\n", 4),
                    doctest::Contains("n.txt:2: coordinate '1e300' is beyond"));
  CHECK_THROWS_WITH(app::parse_node_text<2>("n.txt", "0 0\n1 0\n0 1\n1 1\n2 2\n", 4),
                    doctest::Contains("n.txt:5: the grid has 4 nodes but the file gives more"));
  CHECK(app::parse_node_text<2>("n.txt", "0 0 # origin\n1 0\n\n0 1\n1 1\n", 4).size() == 4);
  // A grid made in code (no node file): spacing 1e120 overflows the corner Jacobian.
  std::vector<Point<3>> x;
  for (int k = 0; k < 8; ++k) x.push_back(Point<3>(1e120 * (k & 1), 1e120 * (k >> 1 & 1), 1e120 * (k >> 2 & 1)));
  const check::Report r = check::positively_oriented(StructuredGrid<3>({1, 1, 1}, x));
  CHECK_FALSE(r.ok);
  CHECK(r.first.find("overflows") != std::string::npos);
  std::vector<Point<2>> tiny;
  for (int k = 0; k < 4; ++k) tiny.push_back(Point<2>(1e-160 * (k & 1), 1e-160 * (k >> 1)));
  CHECK(check::positively_oriented(StructuredGrid<2>({1, 1}, tiny)).first.find("degenerate") != std::string::npos);
  // A read mesh with a NaN node: the commands that measure refuse it, naming the node.
  io::ReadMesh m;
  m.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(std::nan(""), 0, 0)};
  m.node_ids = {1, 2};
  CHECK_THROWS_WITH(io::require_finite_points(m, "m.vtk"),
                    doctest::Contains("m.vtk: node 2 has coordinate nan, not a finite number"));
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
