/// @file fuzz_legacy_vtk.cpp
/// libFuzzer harness: the legacy VTK reader (ASCII and BINARY, 4.2 and 5.1
/// layouts) on arbitrary bytes. Every input must end in a ReadMesh or in a
/// std::exception with one printable line naming the file; anything else
/// (a crash, a sanitizer report, a multi-line message) is a finding.

#include "common/io/vtk_legacy_reader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pillow_fuzz::expect_mesh_or_message([&] { return pillow::io::read_legacy_vtk("fuzz.vtk", text); });
  return 0;
}
