// An allocator for the film's per-pixel buffers: a block of 2 MiB or more is
// aligned to 2 MiB and offered transparent huge pages (adviseHugePages), so
// that the writes scattered over the image (splats, the fold of each
// iteration) need fewer page-table walks. Only a hint: without huge pages the
// buffer is the same.
#pragma once
#include <cstddef>
#include <new>

namespace pl {

constexpr size_t kHugePageBytes = size_t(2) << 20;

// Asks the kernel for 2 MB pages behind [p, p + bytes) where it has them
// (madvise MADV_HUGEPAGE on Linux; nothing elsewhere).
void adviseHugePages(void* p, size_t bytes);
// A block of `bytes` (>= kHugePageBytes) on a 2 MB boundary, huge pages advised; throws std::bad_alloc.
void* allocateHugePageBlock(size_t bytes);
void freeHugePageBlock(void* p);

template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(size_t n) {
        const size_t bytes = n * sizeof(T);
        return static_cast<T*>(bytes < kHugePageBytes ? ::operator new(bytes) : allocateHugePageBlock(bytes));
    }
    void deallocate(T* p, size_t n) {
        if (n * sizeof(T) < kHugePageBytes)
            ::operator delete(p);
        else
            freeHugePageBlock(p);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

}  // namespace pl
