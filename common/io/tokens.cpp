/// @file tokens.cpp
/// Tokens of the ASCII readers (tokens.hpp).

#include "tokens.hpp"

#include <cctype>
#include <limits>

#include "parse_number.hpp"
#include "printable.hpp"
#include "read_mesh.hpp"

namespace pillow::io {

std::string Tokens::next(const std::string& what) {
  if (done()) read_error(file, "ends before " + what);
  return items[at++].first;
}

void Tokens::expect(const std::string& word) {
  const int l = line();
  const std::string s = next(word);
  if (s != word) read_error(file, "line " + std::to_string(l) + ": expected " + word + ", found " + excerpt(s));
}

double Tokens::real(const std::string& what) {
  const int l = line();
  const std::string s = next(what);
  const auto v = parse_double(s);
  if (!v) read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found " + excerpt(s));
  return *v;
}

std::int64_t Tokens::integer(const std::string& what) {
  const int l = line();
  const std::string s = next(what);
  const auto v = parse_int64(s);
  if (!v) read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found " + excerpt(s));
  return *v;
}

int Tokens::small_integer(const std::string& what) {
  const int l = line();
  const std::int64_t v = integer(what);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found " + std::to_string(v));
  return static_cast<int>(v);
}

std::size_t Tokens::count(const std::string& what, std::size_t tokens_each) {
  const int l = line();
  const auto n = integer(what);
  if (n < 0 || (tokens_each && static_cast<std::size_t>(n) > left() / tokens_each))
    read_error(file,
               "line " + std::to_string(l) + ": " + std::to_string(n) + " " + what + " announced, the file is shorter");
  return static_cast<std::size_t>(n);
}

Tokens tokenize(const std::string& file, const std::string& text, int first_line) {
  Tokens t;
  t.file = file;
  int line = first_line;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '\n') ++line;
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const std::size_t j = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    t.items.emplace_back(text.substr(j, i - j), line);
  }
  return t;
}

}  // namespace pillow::io
