#include "freed_memory.hpp"

#include <cstdlib> // before the test below: glibc defines __GLIBC__ in the headers it is included by

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace sw::game {

void keepLargeBlocksOutOfTheHeap() {
#ifdef __GLIBC__
    // Set explicitly, the thresholds no longer adapt (mallopt(3)).
    ::mallopt(M_MMAP_THRESHOLD, 256 * 1024);
    ::mallopt(M_TRIM_THRESHOLD, 1024 * 1024);
#endif
}

void returnFreedMemory() {
#ifdef __GLIBC__
    ::malloc_trim(0); // every arena, the free pages inside each heap too (madvise), not only its top
#endif
}

} // namespace sw::game
