#include "huge_page_allocator.h"
#include <cstdlib>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pl {

void adviseHugePages(void* p, size_t bytes) {
#if defined(__linux__)
    (void)madvise(p, bytes, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

void* allocateHugePageBlock(size_t bytes) {
    const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (!p) throw std::bad_alloc();
    adviseHugePages(p, rounded);
    return p;
}

void freeHugePageBlock(void* p) { std::free(p); }

}  // namespace pl
