/// @file fuzz_cell_file.cpp
/// libFuzzer harness: `refine --select-file FILE` on an 8x8 (first byte
/// even) or 8x8x8 grid.

#include "common/app/selection_spec.hpp"
#include "fuzz_support.hpp"

namespace {
template <int D>
void select(const std::string& text) {
  using namespace pillow;
  Index<D> ext;
  ext.fill(8);
  const StructuredGrid<D> grid(ext);
  UniformRefinementZone<D> zone(ext);
  try {
    app::apply_cell_text<D>("fuzz.txt", text, grid, zone);
  } catch (const std::exception& e) {
    pillow_fuzz::require_one_line(e.what());
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2)
    select<3>(text);
  else
    select<2>(text);
  return 0;
}
