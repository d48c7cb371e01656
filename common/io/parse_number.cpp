/// @file parse_number.cpp
/// Numbers in text (parse_number.hpp).

#include "parse_number.hpp"

#include <charconv>
#include <cmath>

namespace pillow::io {

namespace {
/// `s` without one leading '+' that a number follows (from_chars reads no '+').
std::string_view without_plus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  return s;
}
}  // namespace

std::optional<std::int64_t> parse_int64(std::string_view s) {
  s = without_plus(s);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> parse_double_prefix(std::string_view s, std::size_t& used) {
  const std::size_t plus = without_plus(s).size() != s.size() ? 1 : 0;
  s.remove_prefix(plus);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec ==
      std::errc::result_out_of_range) {  // from_chars leaves v alone: overflow is +-inf, underflow 0, as strtod gives
    used = plus + static_cast<std::size_t>(end - s.data());
    const bool negative = !s.empty() && s[0] == '-';
    std::string_view digits = s.substr(negative ? 1 : 0);
    const auto e = digits.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < digits.size() && digits[e + 1] == '-';
    return tiny ? (negative ? -0.0 : 0.0) : (negative ? -HUGE_VAL : HUGE_VAL);
  }
  if (ec != std::errc() || end == s.data()) return std::nullopt;
  used = plus + static_cast<std::size_t>(end - s.data());
  return v;
}

std::optional<double> parse_double(std::string_view s) {
  std::size_t used = 0;
  const auto v = parse_double_prefix(s, used);
  if (!v || used != s.size()) return std::nullopt;
  return v;
}

}  // namespace pillow::io
