#pragma once
/// @file tokens.hpp
/// Whitespace-separated tokens with the line each starts on, for the ASCII
/// readers (VTK, Gmsh); every parse error names the file and the line.

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "read_mesh.hpp"

namespace pillow::io {

struct Tokens {
  std::string file;
  std::vector<std::pair<std::string, int>> items;
  std::size_t at = 0;
  bool done() const { return at >= items.size(); }
  std::size_t left() const { return items.size() - at; }
  const std::string& peek() const { return items[at].first; }
  int line() const { return done() ? (items.empty() ? 0 : items.back().second) : items[at].second; }
  std::string where() const { return "line " + std::to_string(line()); }
  std::string next(const std::string& what) {
    if (done()) read_error(file, "ends before " + what);
    return items[at++].first;
  }
  /// The next token, which must be `word`.
  void expect(const std::string& word) {
    const int l = line();
    const std::string s = next(word);
    if (s != word) read_error(file, "line " + std::to_string(l) + ": expected " + word + ", found " + excerpt(s));
  }
  template <class T>
  T number(const std::string& what) {
    const int l = line();
    const std::string s = next(what);
    auto bad = [&] { read_error(file, "line " + std::to_string(l) + ": expected " + what + ", found " + excerpt(s)); };
    if constexpr (std::is_floating_point_v<T>) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);  // also reads inf and nan
      if (s.empty() || end != s.c_str() + s.size()) bad();
      return static_cast<T>(v);
    } else {
      std::istringstream in(s);
      T v{};
      in >> v;
      if (in.fail() || !in.eof()) bad();
      return v;
    }
  }
  /// A count announced by the file, bounded by what is left of it (so a
  /// corrupt count gives an error, not a huge allocation).
  std::size_t count(const std::string& what, std::size_t tokens_each) {
    const int l = line();
    const auto n = number<std::int64_t>(what);
    if (n < 0 || (tokens_each && static_cast<std::size_t>(n) > left() / tokens_each))
      read_error(file, "line " + std::to_string(l) + ": " + std::to_string(n) + " " + what + " announced, the file is shorter");
    return static_cast<std::size_t>(n);
  }
};

inline Tokens tokenize(const std::string& file, const std::string& text, int first_line = 1) {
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
