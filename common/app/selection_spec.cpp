/// @file selection_spec.cpp
/// Parsing the user's selection (selection_spec.hpp).

#include "selection_spec.hpp"

namespace pillow::app {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

long parse_integer(const std::string& s, const std::string& what) {
  const auto v = io::parse_int64(s);
  if (!v) throw std::invalid_argument(what + ": " + io::excerpt(s) + " is not an integer");
  return static_cast<long>(*v);
}

double parse_real(const std::string& s, const std::string& what) {
  const auto v = io::parse_double(s);
  if (!v) throw std::invalid_argument(what + ": " + io::excerpt(s) + " is not a number");
  return *v;
}

std::vector<int> parse_grid_extents(const std::string& s) {
  const std::string shown = io::printable(s, 80);  // for messages
  const auto parts = split(s, 'x');
  if (parts.size() != 2 && parts.size() != 3)
    throw std::invalid_argument("--grid " + shown + ": give two (2D) or three (3D) extents, e.g. 12x12x12");
  std::vector<int> out;
  for (const auto& p : parts) {
    const long v = parse_integer(p, "--grid " + shown);
    if (v < 1 || v > 100000)
      throw std::invalid_argument("--grid " + shown + ": every extent must be between 1 and 100000");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace pillow::app
