/// @file adapt_command.cpp
/// The widening of each level (adapt_command.hpp).

#include "adapt_command.hpp"

namespace pillow::app {

std::vector<int> adapt_widening(int levels, int margin) {
  std::vector<int> w(static_cast<std::size_t>(std::max(levels, 0)), 0);
  for (int l = levels - 2; l >= 0; --l) w[l] = (w[l + 1] + margin + 1) / 2;
  return w;
}

}  // namespace pillow::app
