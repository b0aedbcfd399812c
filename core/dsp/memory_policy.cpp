#include "dsp/memory_policy.h"

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rb::dsp {

void returnLargeBlocksToSystem() {
#if defined(__GLIBC__)
  // Setting the threshold also turns glibc's dynamic adjustment of it off.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

}  // namespace rb::dsp
