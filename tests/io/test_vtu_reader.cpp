// io/vtu_reader.hpp: size headers read exactly.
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
