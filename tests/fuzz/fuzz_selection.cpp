/// @file fuzz_selection.cpp
/// libFuzzer harness: the command line's text parsers. Line 1 is a --grid
/// value (parse_grid_extents; grids of more than 4096 cells are skipped to
/// keep runs short); every further line is a --select / --unselect spec
/// (box:..., sphere:...), alternately, applied to that grid; the same lines
/// are also parsed as --max-memory sizes and render --cut planes.

#include <sstream>

#include "common/app/memory_budget.hpp"
#include "common/app/selection_spec.hpp"
#include "fuzz_support.hpp"
#include "src3d/cutaway.hpp"

namespace {
template <int D>
void apply_all(const std::vector<int>& extents, const std::vector<std::string>& specs) {
  using namespace pillow;
  Index<D> ext;
  for (int d = 0; d < D; ++d) ext[d] = extents[static_cast<std::size_t>(d)];
  const StructuredGrid<D> grid(ext);
  UniformRefinementZone<D> zone(ext);
  for (std::size_t k = 0; k < specs.size(); ++k) {
    try {
      app::apply_selection<D>(specs[k], k % 2 == 0, grid, zone);
    } catch (const std::exception& e) {
      pillow_fuzz::require_one_line(e.what());
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> specs;
  for (std::string s; std::getline(in, s) && specs.size() < 16;) specs.push_back(s);
  for (const std::string& s : specs) {
    try {
      (void)pillow::app::parse_memory_size(s, "--max-memory");
    } catch (const std::exception& e) {
      pillow_fuzz::require_one_line(e.what());
    }
    try {
      (void)pillow::parse_cut(s);
    } catch (const std::exception& e) {
      pillow_fuzz::require_one_line(e.what());
    }
  }
  std::vector<int> extents;
  try {
    extents = pillow::app::parse_grid_extents(line);
  } catch (const std::exception& e) {
    pillow_fuzz::require_one_line(e.what());
    return 0;
  }
  long cells = 1;
  for (int e : extents) cells *= e;
  if (cells > 4096) return 0;
  if (extents.size() == 2)
    apply_all<2>(extents, specs);
  else
    apply_all<3>(extents, specs);
  return 0;
}
