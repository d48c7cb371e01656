#pragma once
/// @file printable.hpp
/// Messages are one printable line (issue 12): bytes a terminal would act on
/// (control characters, DEL, bytes that are not valid UTF-8) are shown as
/// \xNN, and text longer than a limit is cut with "...". Used for every
/// fragment of a user's file quoted in a message (excerpt()) and, as a last
/// guard, for every message the command line prints.

#include <cstddef>
#include <string>
#include <string_view>

namespace pillow::io {

/// Length of the valid UTF-8 sequence of two to four bytes at s[i], or 0.
std::size_t utf8_sequence(std::string_view s, std::size_t i);

/// `s` as one printable line of at most about `limit` characters.
std::string printable(std::string_view s, std::size_t limit = 400);

/// A fragment of a file for a message: printable, at most 40 characters, in quotes.
std::string excerpt(std::string_view s);

}  // namespace pillow::io
