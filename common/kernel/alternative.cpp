/// @file alternative.cpp
/// The Alternatives' letters (alternative.hpp).

#include "alternative.hpp"

namespace pillow {

char to_char(Alternative a) { return "ABCD"[static_cast<int>(a)]; }

std::optional<Alternative> parse_alternative(std::string_view s) {
  if (s.size() != 1) return std::nullopt;
  switch (s[0]) {
    case 'A':
    case 'a':
      return Alternative::A;
    case 'B':
    case 'b':
      return Alternative::B;
    case 'C':
    case 'c':
      return Alternative::C;
    case 'D':
    case 'd':
      return Alternative::D;
  }
  return std::nullopt;
}

}  // namespace pillow
