/// @file large_page_allocation.cpp
/// The programs' (`pillowref`, the benchmarks) global operator new: std::malloc, and for a block of
/// kLargeBlock bytes or more, madvise(MADV_HUGEPAGE) on the pages it spans, so that Linux backs it with
/// transparent huge pages where the system allows them only on request (Debian's default, "madvise").
///
/// Why: a refinement or a check fills large arrays once (elements, faces, buckets), and each 4 KiB page
/// touched for the first time is a page fault. On the 64³ ball (429 200 hexes; README "Speed and memory")
/// `pillowref check` took 213 000 faults and a third of its time in them; with huge pages 9 000.
/// The advice changes no result: it is ignored where THP is off, and a failed madvise is not an error.
/// Linked into the executables only (never into the layers' libraries, whose users choose their own
/// allocator), and left out of the sanitizer builds, whose runtime provides operator new itself.

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

/// Blocks at least this large get the advice (two huge pages: a smaller block rarely holds an aligned one).
constexpr std::size_t kLargeBlock = std::size_t{4} << 20;
constexpr std::uintptr_t kPage = 4096;

void* allocate(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  if (n >= kLargeBlock) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (a + kPage - 1) & ~(kPage - 1), last = (a + n) & ~(kPage - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif
