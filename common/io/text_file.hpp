#pragma once
/// @file text_file.hpp
/// Reading a whole input file with its work bounded before it starts
/// (issue 12): only regular files unless ReadOptions::allow_special_files (a
/// FIFO or a device may never end); a directory named with a one-line
/// message; a file larger than ReadOptions::max_bytes refused before it is
/// read; and, when the caller says what the first bytes must look like, the
/// rest read only after they passed.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

#include "read_mesh.hpp"

namespace pillow::io {

struct ReadOptions {
  bool allow_special_files = false;  ///< read FIFOs and character devices too (`--allow-special-files`)
  std::uint64_t max_bytes = std::numeric_limits<std::uint64_t>::max();  ///< largest file read
};

/// How much of a file is looked at before the rest is read.
inline constexpr std::size_t kHeaderBytes = 64 * 1024;

/// Given the first bytes of a file (at most kHeaderBytes; all of it when
/// shorter), an empty string when they may start the file, else what is wrong.
using HeaderCheck = std::function<std::string(std::string_view)>;

namespace detail {
/// The checks made before a file is read: it exists, is not a directory,
/// is a regular file (or allowed), and its first bytes pass `header`.
/// @return whether it is a regular file.
bool open_checks(const std::string& file, const std::string& what, const ReadOptions& opt, const HeaderCheck& header,
                 std::string* head_out);
}  // namespace detail

/// Check a file as read_whole_file() would before reading it (existence,
/// kind, first bytes), without reading the rest: the command line does this
/// before it estimates the memory the file will take.
void check_before_reading(const std::string& file, const std::string& what, const ReadOptions& opt = {},
                          const HeaderCheck& header = {});

/// @param what  the file's kind for messages ("a mesh file", "a node file").
/// @throws std::runtime_error with a one-line message naming the file.
std::string read_whole_file(const std::string& file, const std::string& what, const ReadOptions& opt = {},
                            const HeaderCheck& header = {});

/// A text input of the command line (node file, cell file), bounded as above.
std::string read_text_file(const std::string& file, const std::string& what, const ReadOptions& opt = {});

}  // namespace pillow::io
