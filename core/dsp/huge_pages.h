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

// v.reserve(n), its storage offered huge pages before anything is written to it.
template <typename Vector>
void reserveHuge(Vector& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace rb::dsp
