/// @file smooth_options.cpp
/// The smoothing methods by name (smooth_options.hpp).

#include "smooth_options.hpp"

namespace pillow {

std::string_view to_string(SmoothMethod m) {
  switch (m) {
    case SmoothMethod::None: return "none";
    case SmoothMethod::Laplace: return "laplace";
    case SmoothMethod::Optimize: return "optimize";
  }
  return "?";
}

std::optional<SmoothMethod> parse_smooth_method(const std::string& s) {
  if (s == "none") return SmoothMethod::None;
  if (s == "laplace") return SmoothMethod::Laplace;
  if (s == "optimize") return SmoothMethod::Optimize;
  return std::nullopt;
}

}  // namespace pillow
