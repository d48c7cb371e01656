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
