// A large float array that starts, and resets to, all zeros without writing
// them: its pages come from the kernel already zeroed (an anonymous mmap) and
// are touched only where samples land; zero() hands them back (madvise
// MADV_DONTNEED). A render restart with 65 technique buffers (0.5 GB at
// 512x512) then costs microseconds instead of a 0.5 GB memset and copy.
#pragma once
#include <cstddef>

namespace pl {

class ZeroedBuffer {
public:
    explicit ZeroedBuffer(size_t count = 0);  // throws std::bad_alloc
    ~ZeroedBuffer();
    ZeroedBuffer(ZeroedBuffer&& o) noexcept;
    ZeroedBuffer& operator=(ZeroedBuffer&& o) noexcept;
    ZeroedBuffer(const ZeroedBuffer&) = delete;
    ZeroedBuffer& operator=(const ZeroedBuffer&) = delete;

    float* data() { return data_; }
    const float* data() const { return data_; }
    size_t size() const { return count_; }
    void zero();  // every element 0 again

private:
    void release();
    float* data_ = nullptr;
    size_t count_ = 0, bytes_ = 0;
};

}  // namespace pl
