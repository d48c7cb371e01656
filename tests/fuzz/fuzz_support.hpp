#pragma once
/// @file fuzz_support.hpp
/// What every harness asserts beyond "no crash, no sanitizer report": an
/// input that is refused is refused with one printable line (issue 12).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace pillow_fuzz {

/// Abort (a libFuzzer finding) when `message` is not one printable line.
/// @param multiline  a report of several lines: check each line instead.
inline void require_one_line(const std::string& message, bool multiline = false) {
  for (unsigned char c : message)
    if ((c < 0x20 && !(multiline && c == '\n')) || c == 0x7f) {
      std::fprintf(stderr, "message with a control byte 0x%02x: %s\n", c, message.c_str());
      std::abort();
    }
}

/// Run a reader: it returns a mesh or throws a std::exception whose message is one line.
template <class Read>
void expect_mesh_or_message(Read&& read) {
  try {
    (void)read();
  } catch (const std::exception& e) {
    require_one_line(e.what());
  }
}

}  // namespace pillow_fuzz
