/// @file fuzz_msh.cpp
/// libFuzzer harness: the Gmsh reader (MSH 4.1 and 2.2 ASCII).

#include "common/io/gmsh_reader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pillow_fuzz::expect_mesh_or_message([&] { return pillow::io::read_gmsh("fuzz.msh", text); });
  return 0;
}
