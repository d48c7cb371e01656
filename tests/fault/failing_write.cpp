/// @file failing_write.cpp
/// A test-only LD_PRELOAD library (never linked into pillowref): write(2)
/// on any descriptor but 0-2 fails with ENOSPC once PILLOW_FAIL_WRITE_AFTER
/// bytes have been written, as on a full file system, so that the fault
/// tests can check that no run reports success over a broken file.

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace {
long long budget() {
  static const long long b = [] {
    const char* v = std::getenv("PILLOW_FAIL_WRITE_AFTER");
    return v ? std::atoll(v) : -1;
  }();
  return b;
}
long long written = 0;
}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t n) {
  using Write = ssize_t (*)(int, const void*, size_t);
  static const Write real = reinterpret_cast<Write>(dlsym(RTLD_NEXT, "write"));
  if (fd > 2 && budget() >= 0) {
    if (written >= budget()) {
      errno = ENOSPC;
      return -1;
    }
    if (written + static_cast<long long>(n) > budget())
      n = static_cast<size_t>(budget() - written);  // a short write first, as a full disk gives
  }
  const ssize_t w = real(fd, buf, n);
  if (w > 0 && fd > 2) written += w;
  return w;
}
