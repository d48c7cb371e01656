/// @file printable.cpp
/// One printable line (printable.hpp).

#include "printable.hpp"

namespace pillow::io {

std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  unsigned minimum = 0;
  unsigned code = 0;
  if (b >= 0xc2 && b <= 0xdf)
    n = 2, code = b & 0x1f, minimum = 0x80;
  else if (b >= 0xe0 && b <= 0xef)
    n = 3, code = b & 0x0f, minimum = 0x800;
  else if (b >= 0xf0 && b <= 0xf4)
    n = 4, code = b & 0x07, minimum = 0x10000;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto c = static_cast<unsigned char>(s[i + k]);
    if ((c & 0xc0) != 0x80) return 0;
    code = (code << 6) | (c & 0x3f);
  }
  if (code < minimum || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return n;
}

std::string printable(std::string_view s, std::size_t limit) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (out.size() >= limit) {
      out += "...";
      break;
    }
    const auto b = static_cast<unsigned char>(s[i]);
    if (b >= 0x20 && b < 0x7f) {
      out += static_cast<char>(b);
      ++i;
    } else if (const std::size_t n = b >= 0x80 ? utf8_sequence(s, i) : 0) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      out += "\\x";
      out += hex[b >> 4];
      out += hex[b & 15];
      ++i;
    }
  }
  return out;
}

std::string excerpt(std::string_view s) {
  std::string out(1, '\'');  // built by appending: GCC 12 warns (-Wrestrict, falsely) on "'" + std::string
  out += printable(s, 40);
  out += '\'';
  return out;
}

}  // namespace pillow::io
