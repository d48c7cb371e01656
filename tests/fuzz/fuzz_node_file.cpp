/// @file fuzz_node_file.cpp
/// libFuzzer harness: `refine --nodes FILE`. The first byte picks a small
/// grid (2x2, 3x2, 2x2x2, 1x2x2); the rest is the node file. Coordinates
/// that parse, give a positively oriented grid and pass its checks are
/// refined (cell 0 selected, Alternative D) with every claim checked, as
/// `pillowref refine` does: no input may crash it or trip a sanitizer.

#include "common/app/selection_spec.hpp"
#include "common/check/claims.hpp"
#include "common/check/input_grid.hpp"
#include "fuzz_support.hpp"

namespace {
template <int D>
void refine_with_nodes(const pillow::Index<D>& ext, const std::string& text) {
  using namespace pillow;
  const StructuredGrid<D> uniform(ext);
  std::vector<Point<D>> nodes;
  try {
    nodes = app::parse_node_text<D>("fuzz.txt", text, uniform.node_count());
  } catch (const std::exception& e) {
    pillow_fuzz::require_one_line(e.what());
    return;
  }
  const StructuredGrid<D> grid(ext, nodes);
  if (!check::positively_oriented(grid).ok) return;
  UniformRefinementZone<D> zone(ext);
  zone.set(0, true);
  (void)check::refine_and_check(grid, zone, RefinementOptions{});
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 10000) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      refine_with_nodes<2>({2, 2}, text);
      break;
    case 1:
      refine_with_nodes<2>({3, 2}, text);
      break;
    case 2:
      refine_with_nodes<3>({2, 2, 2}, text);
      break;
    default:
      refine_with_nodes<3>({1, 2, 2}, text);
      break;
  }
  return 0;
}
