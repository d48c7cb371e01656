/// @file fuzz_vtu.cpp
/// libFuzzer harness: the VTK XML reader (ascii, inline base64, appended raw
/// and base64, zlib, UInt32/UInt64 headers, either byte order), with the
/// inflated size bounded as `pillowref check` bounds it.

#include "common/io/vtu_reader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pillow_fuzz::expect_mesh_or_message([&] { return pillow::io::read_vtu("fuzz.vtu", text, std::uint64_t{64} << 20); });
  return 0;
}
