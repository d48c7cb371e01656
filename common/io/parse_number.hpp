#pragma once
/// @file parse_number.hpp
/// Numbers in text, the one parser of the project (mesh readers, node and
/// cell files, every command-line value): std::from_chars, so a number is
/// read exactly (correctly rounded) and without locale, the whole token or
/// nothing.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace pillow::io {

/// A decimal integer ("42", "-7", "+3"), the whole of `s`, within int64.
std::optional<std::int64_t> parse_int64(std::string_view s);

/// A real number as std::from_chars reads one ("1.5", "-2e-3", "inf",
/// "nan"), with an optional leading '+', the whole of `s`.
std::optional<double> parse_double(std::string_view s);

/// A real number at the start of `s`; `used` is set to the characters it took.
std::optional<double> parse_double_prefix(std::string_view s, std::size_t& used);

}  // namespace pillow::io
