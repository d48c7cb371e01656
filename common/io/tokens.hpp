#pragma once
/// @file tokens.hpp
/// Whitespace-separated tokens with the line each starts on, for the ASCII
/// readers (VTK XML ascii arrays, Gmsh); every parse error names the file and
/// the line. Internal to the readers of this folder.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pillow::io {

struct Tokens {
  std::string file;
  std::vector<std::pair<std::string, int>> items;  ///< (token, line)
  std::size_t at = 0;
  bool done() const { return at >= items.size(); }
  std::size_t left() const { return items.size() - at; }
  const std::string& peek() const { return items[at].first; }
  int line() const { return done() ? (items.empty() ? 0 : items.back().second) : items[at].second; }
  std::string where() const { return "line " + std::to_string(line()); }
  /// The next token; @throws naming `what` when there is none.
  std::string next(const std::string& what);
  /// The next token, which must be `word`.
  void expect(const std::string& word);
  /// The next token as a real number (parse_number.hpp: also inf and nan).
  double real(const std::string& what);
  /// The next token as a decimal integer.
  std::int64_t integer(const std::string& what);
  /// The next token as a decimal integer that fits an int.
  int small_integer(const std::string& what);
  /// A count announced by the file, bounded by what is left of it (so a
  /// corrupt count gives an error, not a huge allocation).
  std::size_t count(const std::string& what, std::size_t tokens_each);
};

/// The tokens of `text`, named `file` in messages, lines counted from `first_line`.
Tokens tokenize(const std::string& file, const std::string& text, int first_line = 1);

}  // namespace pillow::io
