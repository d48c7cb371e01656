// io/printable.hpp: messages are one printable line.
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
