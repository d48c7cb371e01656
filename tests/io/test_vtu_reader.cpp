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
#include "support/scratch_files.hpp"

using namespace pillow;
using namespace pillow_test;
namespace fs = std::filesystem;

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
