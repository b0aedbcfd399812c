#include "dsp/huge_pages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>

namespace rb::dsp {

namespace {

std::atomic<std::size_t> advisedBelow{0};  // allocations below this come from the advised heap

}  // namespace

void offerHeapHugePages(std::size_t stretch, std::size_t largest) {
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(largest));
  mallopt(M_TOP_PAD, static_cast<int>(stretch));
  char* const before = static_cast<char*>(::sbrk(0));
  // More than the top holds, so the heap grows; volatile, or the compiler drops the pair.
  void* volatile probe = std::malloc(std::size_t{1} << 20);
  std::free(probe);
  char* const after = static_cast<char*>(::sbrk(0));
  if (before == reinterpret_cast<char*>(-1) || after <= before) return;
  adviseHugePages(before, static_cast<std::size_t>(after - before));
  if (after - before >= static_cast<std::ptrdiff_t>(stretch)) advisedBelow = largest;
}

bool heapOffersHugePagesFor(std::size_t bytes) {
  return bytes < advisedBelow;
}

void adviseHugePages(void* p, std::size_t bytes) {
  const auto begin = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (begin + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  const std::uintptr_t last = (begin + bytes) / kHugePageBytes * kHugePageBytes;
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace rb::dsp
