#include "zeroed_buffer.h"
#include "huge_page_allocator.h"
#include <sys/mman.h>
#include <new>
#include <utility>

namespace pl {

ZeroedBuffer::ZeroedBuffer(size_t count) : count_(count), bytes_(count * sizeof(float)) {
    if (bytes_ == 0) return;
    void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<float*>(p);
    // 2 MB pages where the kernel has them: samples land all over the
    // technique buffers, and 4 KB pages would miss the TLB on most of them.
    adviseHugePages(p, bytes_);
}

ZeroedBuffer::~ZeroedBuffer() { release(); }

ZeroedBuffer::ZeroedBuffer(ZeroedBuffer&& o) noexcept
    : data_(std::exchange(o.data_, nullptr)), count_(std::exchange(o.count_, 0)), bytes_(std::exchange(o.bytes_, 0)) {}

ZeroedBuffer& ZeroedBuffer::operator=(ZeroedBuffer&& o) noexcept {
    if (this != &o) {
        release();
        data_ = std::exchange(o.data_, nullptr);
        count_ = std::exchange(o.count_, 0);
        bytes_ = std::exchange(o.bytes_, 0);
    }
    return *this;
}

void ZeroedBuffer::release() {
    if (data_) munmap(data_, bytes_);
    data_ = nullptr;
}

// Private anonymous pages read back as zeros after MADV_DONTNEED.
void ZeroedBuffer::zero() {
    if (data_) madvise(data_, bytes_, MADV_DONTNEED);
}

}  // namespace pl
