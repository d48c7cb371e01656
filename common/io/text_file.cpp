/// @file text_file.cpp
/// Bounded reading of an input file (text_file.hpp).

#include "text_file.hpp"

namespace pillow::io {

bool detail::open_checks(const std::string& file, const std::string& what, const ReadOptions& opt,
                         const HeaderCheck& header, std::string* head_out) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) read_error(file, std::string("cannot open (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) read_error(file, "is a directory, not " + what);
  const bool regular = S_ISREG(st.st_mode);
  if (!regular && !opt.allow_special_files)
    read_error(file, std::string("is ") +
                         (S_ISCHR(st.st_mode)    ? "a character device"
                          : S_ISBLK(st.st_mode)  ? "a block device"
                          : S_ISFIFO(st.st_mode) ? "a FIFO"
                                                 : "a socket") +
                         ", not a regular file (--allow-special-files reads it anyway)");
  if (!regular || !header) return regular;  // a FIFO's first bytes cannot be read twice: checked as they arrive
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) read_error(file, std::string("cannot open (") + std::strerror(errno) + ")");
  std::string head(kHeaderBytes, '\0');
  std::size_t have = 0;
  while (have < head.size()) {
    const ssize_t n = ::read(fd, head.data() + have, head.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    have += static_cast<std::size_t>(n);
  }
  ::close(fd);
  head.resize(have);
  if (const std::string p = header(head); !p.empty()) read_error(file, p);
  if (head_out) *head_out = std::move(head);
  return regular;
}

void check_before_reading(const std::string& file, const std::string& what, const ReadOptions& opt,
                          const HeaderCheck& header) {
  detail::open_checks(file, what, opt, header, nullptr);
}

std::string read_whole_file(const std::string& file, const std::string& what, const ReadOptions& opt,
                            const HeaderCheck& header) {
  const bool regular = detail::open_checks(file, what, opt, header, nullptr);
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) read_error(file, std::string("cannot open (") + std::strerror(errno) + ")");
  if (regular && static_cast<std::uint64_t>(st.st_size) > opt.max_bytes)
    read_error(file, "is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(opt.max_bytes) +
                         " bytes --max-memory allows to read");
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) read_error(file, std::string("cannot open (") + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  std::string text;
  if (regular) text.reserve(static_cast<std::size_t>(st.st_size) + (1 << 16));
  bool header_checked = regular || !header;
  static constexpr std::size_t kChunk = 1 << 16;
  while (true) {
    const std::size_t at = text.size();
    text.resize(at + kChunk);
    const ssize_t n = ::read(fd, text.data() + at, kChunk);
    if (n < 0 && errno == EINTR) {
      text.resize(at);
      continue;
    }
    if (n < 0) read_error(file, std::string("read failed (") + std::strerror(errno) + ")");
    text.resize(at + static_cast<std::size_t>(n));
    if (text.size() > opt.max_bytes)
      read_error(file, "is longer than the " + std::to_string(opt.max_bytes) + " bytes --max-memory allows to read");
    if (!header_checked && (text.size() >= kHeaderBytes || n == 0)) {
      header_checked = true;
      if (const std::string p = header(std::string_view(text).substr(0, kHeaderBytes)); !p.empty()) read_error(file, p);
    }
    if (n == 0) break;
  }
  return text;
}

std::string read_text_file(const std::string& file, const std::string& what, const ReadOptions& opt) {
  return read_whole_file(file, "a " + what, opt);
}

}  // namespace pillow::io
