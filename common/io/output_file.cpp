/// @file output_file.cpp
/// OutputFile (output_file.hpp) on POSIX and Linux calls: openat(O_TMPFILE),
/// linkat through /proc/self/fd, renameat, fsync.

#include "output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <streambuf>
#include <system_error>
#include <vector>

namespace pillow::io {

namespace {

std::string reason(int err) { return std::strerror(err); }

/// A stream buffer over a file descriptor that remembers the first error.
class FdStreamBuf : public std::streambuf {
 public:
  FdStreamBuf() : buffer_(std::size_t{1} << 20) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  void attach(int fd) { fd_ = fd; }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(buffer_.size() / 2)) {  // large blocks go straight through
      if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const auto n = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return write_all(buffer_.data(), n);
  }
  bool write_all(const char* p, std::size_t n) {
    if (error_) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        error_ = w < 0 ? errno : EIO;
        return false;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }

  std::vector<char> buffer_;
  int fd_ = -1;
  int error_ = 0;
};

const char* file_kind(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

/// A name for a temporary beside `base` that no other run picks: pid, time, counter.
std::string temporary_name(const std::string& base) {
  static std::atomic<unsigned> counter{0};
  const auto t = std::chrono::steady_clock::now().time_since_epoch().count();
  return "." + base + ".pillowref-" + std::to_string(::getpid()) + "-" + std::to_string(t % 1000000007) + "-" +
         std::to_string(counter++);
}

}  // namespace

struct OutputFile::State {
  std::string path;  ///< as given
  std::string dir;   ///< the target's directory
  std::string base;  ///< the target's name in dir
  int dirfd = -1;
  int fd = -1;
  std::string temp;  ///< the temporary's name in dir, once it has one
  bool keep_mode = false;
  mode_t mode = 0;
  bool published = false;
  FdStreamBuf buf;
  std::ostream out{&buf};

  [[noreturn]] void fail(const std::string& what, int err) const {
    throw std::runtime_error(path + ": " + what + ": " + reason(err));
  }
};

OutputFile::OutputFile(std::string path, Temporary kind) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = std::move(path);
  if (s.path.empty()) throw std::runtime_error("an output path is empty");
  namespace fs = std::filesystem;
  fs::path target = s.path;
  struct stat st {};
  if (::lstat(s.path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    std::error_code ec;
    target = fs::weakly_canonical(s.path, ec);  // write through the link
    if (ec) throw std::runtime_error(s.path + ": cannot follow the symbolic link: " + ec.message());
  }
  if (::stat(target.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw std::runtime_error(s.path + ": exists and is " + file_kind(st.st_mode) +
                               "; refusing to replace it (give the path of a regular file)");
    s.keep_mode = true;
    s.mode = st.st_mode & 07777;
  }
  s.base = target.filename().string();
  if (s.base.empty() || s.base == "." || s.base == "..") throw std::runtime_error(s.path + ": not a file name");
  s.dir = target.has_parent_path() ? target.parent_path().string() : ".";
  s.dirfd = ::open(s.dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (s.dirfd < 0) s.fail("cannot write in directory " + s.dir, errno);
  if (kind == Temporary::Unnamed) s.fd = ::openat(s.dirfd, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (kind == Temporary::Named ||
      (s.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL || errno == ENOENT))) {
    for (int tries = 0; s.fd < 0 && tries < 100; ++tries) {  // no O_TMPFILE here: a named, exclusive temporary
      const std::string name = temporary_name(s.base);
      s.fd = ::openat(s.dirfd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (s.fd >= 0)
        s.temp = name;
      else if (errno != EEXIST)
        break;
    }
  }
  if (s.fd < 0) {
    const int err = errno;
    ::close(s.dirfd);
    s.dirfd = -1;
    s.fail("cannot create a file in " + s.dir, err);
  }
  s.buf.attach(s.fd);
  if (kind == Temporary::Named) {  // the library opens it by name
    ::close(s.fd);
    s.fd = -1;
  }
}

OutputFile::~OutputFile() {
  State& s = *state_;
  if (s.fd >= 0) ::close(s.fd);
  if (!s.published && !s.temp.empty()) ::unlinkat(s.dirfd, s.temp.c_str(), 0);
  if (s.dirfd >= 0) ::close(s.dirfd);
}

std::ostream& OutputFile::stream() { return state_->out; }
const std::string& OutputFile::path() const { return state_->path; }
std::string OutputFile::temporary_path() const { return state_->dir + "/" + state_->temp; }

void OutputFile::stage() {
  State& s = *state_;
  if (s.fd < 0) {  // Temporary::Named, written by a library: sync it by name
    const int fd = ::openat(s.dirfd, s.temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) s.fail("the finished file is missing", errno);
    if (s.keep_mode && ::fchmod(fd, s.mode) != 0) {
      const int err = errno;
      ::close(fd);
      s.fail("cannot keep the file's permissions", err);
    }
    const bool synced = ::fsync(fd) == 0;
    const int err = errno;
    ::close(fd);
    if (!synced) s.fail("write failed (fsync)", err);
    return;
  }
  s.out.flush();
  if (s.buf.error()) s.fail("write failed", s.buf.error());
  if (!s.out) throw std::runtime_error(s.path + ": write failed");
  if (s.keep_mode && ::fchmod(s.fd, s.mode) != 0) s.fail("cannot keep the file's permissions", errno);
  if (::fsync(s.fd) != 0) s.fail("write failed (fsync)", errno);
  if (s.temp.empty()) {  // O_TMPFILE: give it a name
    const std::string proc = "/proc/self/fd/" + std::to_string(s.fd);
    for (int tries = 0; s.temp.empty(); ++tries) {
      const std::string name = temporary_name(s.base);
      if (::linkat(AT_FDCWD, proc.c_str(), s.dirfd, name.c_str(), AT_SYMLINK_FOLLOW) == 0 ||
          ::linkat(s.fd, "", s.dirfd, name.c_str(), AT_EMPTY_PATH) == 0) {
        s.temp = name;
      } else if (errno != EEXIST || tries > 100) {
        s.fail("cannot name the finished file", errno);
      }
    }
  }
  const int fd = s.fd;
  s.fd = -1;
  if (::close(fd) != 0) s.fail("write failed (close)", errno);
}

void OutputFile::publish() {
  State& s = *state_;
  if (s.temp.empty()) throw std::logic_error(s.path + ": published before it was staged");
  if (::renameat(s.dirfd, s.temp.c_str(), s.dirfd, s.base.c_str()) != 0)
    s.fail("cannot move the finished file into place", errno);
  s.temp.clear();
  s.published = true;
  ::fsync(s.dirfd);  // the rename itself durable; a file system without directory fsync is no error
}

void OutputFile::retract() noexcept {
  State& s = *state_;
  if (s.published) ::unlinkat(s.dirfd, s.base.c_str(), 0);
  s.published = false;
}

void commit_together(const std::vector<OutputFile*>& files) {
  for (OutputFile* f : files) f->stage();
  std::size_t done = 0;
  try {
    for (; done < files.size(); ++done) files[done]->publish();
  } catch (...) {
    for (std::size_t k = 0; k < done; ++k) files[k]->retract();
    throw;
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  OutputFile f(path);
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  commit_together({&f});
}

}  // namespace pillow::io
