/// @file nested_refine.cpp
/// The `--level` arguments (nested_refine.hpp).

#include <algorithm>
#include <stdexcept>

#include "../io/printable.hpp"
#include "nested_refine.hpp"
#include "selection_spec.hpp"

namespace pillow::app {

std::vector<LevelSpec> parse_level_specs(const std::vector<std::string>& args) {
  std::vector<LevelSpec> out;
  int deepest = 1;
  for (const std::string& a : args) {
    const std::string where = "--level " + io::printable(a, 80);
    const auto colon = a.find(':');
    if (colon == std::string::npos) throw std::invalid_argument(where + ": expected L:SPEC, e.g. 2:box:4:8,4:8");
    const long l = parse_integer(a.substr(0, colon), where + ": the level");
    if (l < 2) throw std::invalid_argument(where + ": level " + std::to_string(l) + ": levels start at 2 (--select is level 1)");
    if (l > 8) throw std::invalid_argument(where + ": level " + std::to_string(l) + ": at most 8 levels");
    out.push_back({static_cast<int>(l), a.substr(colon + 1)});
    deepest = std::max(deepest, static_cast<int>(l));
  }
  for (int l = 2; l <= deepest; ++l)
    if (std::none_of(out.begin(), out.end(), [l](const LevelSpec& s) { return s.level == l; }))
      throw std::invalid_argument("--level " + std::to_string(deepest) + ":...: level " + std::to_string(l) +
                                  " has no region (give --level " + std::to_string(l) + ":SPEC)");
  return out;
}

}  // namespace pillow::app
