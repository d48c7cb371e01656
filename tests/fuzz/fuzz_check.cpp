/// @file fuzz_check.cpp
/// libFuzzer harness: the `pillowref check` pipeline. The first byte picks
/// the reader (legacy VTK, VTU, MSH); a mesh that reads is checked without
/// an original and against a unit grid of 2^D cells with one cell selected,
/// as `pillowref check --grid 2x2x2 --select box:0:1,0:1,0:1` would.

#include <optional>

#include "common/check/external/mesh_check.hpp"
#include "common/io/mesh_reader.hpp"
#include "fuzz_support.hpp"

namespace {
template <int D>
void check_both_ways(const pillow::io::ReadMesh& m) {
  using namespace pillow;
  check::MeshCheckOptions opt;
  (void)check::check_mesh<D>(m, "fuzz", std::nullopt, opt);
  Index<D> ext;
  ext.fill(2);
  const StructuredGrid<D> grid(ext);
  UniformRefinementZone<D> zone(ext);
  zone.set(0, true);
  const std::optional<check::OriginalDomain<D>> domain = check::original_from_grid<D>(grid, &zone);
  const check::MeshCheckReport r = check::check_mesh<D>(m, "fuzz", domain, opt);
  pillow_fuzz::require_one_line(check::to_text(r, 5), true);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 200000) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto format = static_cast<pillow::io::InputFormat>(data[0] % 3);
  pillow::io::ReadMesh m;
  try {
    m = pillow::io::parse_mesh("fuzz", format, text, std::uint64_t{64} << 20);
  } catch (const std::exception& e) {
    pillow_fuzz::require_one_line(e.what());
    return 0;
  }
  if (m.cells.size() + m.other_cells.size() > 4000) return 0;  // keep each run short
  if (m.dimension == 2) check_both_ways<2>(m);
  if (m.dimension == 3) check_both_ways<3>(m);
  return 0;
}
