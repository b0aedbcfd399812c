#pragma once
// Large buffers and Linux's transparent huge pages (THP, "madvise" mode on most systems).
#include <cstddef>

namespace rb::dsp {

// Offers the whole 2 MB pages inside [p, p + bytes) huge pages: a buffer of several MB then
// faults in as a few 2 MB pages instead of thousands of 4 kB ones (page faults on fresh
// buffers were the largest single cost of a whole `analyze` run). Advice only: smaller ranges,
// and systems without THP, keep 4 kB pages.
void adviseHugePages(void* p, std::size_t bytes);

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Has malloc serve every allocation below `largest` from its heap (mallopt(3) M_MMAP_THRESHOLD),
// grows the heap once by `stretch` of address space (M_TOP_PAD; nothing is touched) and offers
// that stretch huge pages. For a process whose threads share one arena (M_ARENA_MAX 1): a
// short-lived command-line analysis. Call it at the start of main(), before any thread. A heap
// that grows past the stretch, or cannot grow by sbrk, goes on with 4 kB pages.
void offerHeapHugePages(std::size_t stretch, std::size_t largest);
// True when an allocation of `bytes` comes from a heap offerHeapHugePages() offered huge pages:
// the buffer then needs no 2 MB alignment of its own (which leaves holes the next buffers do not
// fit in).
bool heapOffersHugePagesFor(std::size_t bytes);

// v.reserve(n), its storage offered huge pages before anything is written to it.
template <typename Vector>
void reserveHuge(Vector& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace rb::dsp
