// The film's pixel buffers (renderer/huge_page_allocator.h): a block of 2 MiB
// or more starts on a 2 MiB boundary, where one huge page can back it; a
// smaller one comes from operator new. Both hold what they are given and go
// back the way they came (the ASan build reports a block freed the wrong way).
#include <gtest/gtest.h>
#include <cstdint>
#include <vector>
#include "renderer/huge_page_allocator.h"

using namespace pl;

namespace {
constexpr size_t kHuge = kHugePageBytes;
bool onHugePage(const void* p) { return reinterpret_cast<uintptr_t>(p) % kHuge == 0; }
}  // namespace

TEST(HugePageAllocator, LargeBlocksStartOnAHugePage) {
    // Exactly 2 MiB, a 512x512 film's sums (6 MiB), and a size that is not a multiple of 2 MiB.
    for (size_t n : {kHuge / sizeof(double), size_t(512) * 512 * 3, kHuge / sizeof(double) * 3 + 1}) {
        std::vector<double, HugePageAllocator<double>> v(n, 1.5);
        EXPECT_TRUE(onHugePage(v.data())) << n;
        v.back() = 2.5;  // the last element is inside the block
        EXPECT_EQ(v.front() + v.back(), 4.0);
    }
}

TEST(HugePageAllocator, SmallBlocksAreOrdinaryAndGrowIntoLargeOnes) {
    std::vector<float, HugePageAllocator<float>> v(96 * 96 * 3, 0.f);  // 108 KB
    EXPECT_EQ(v.size(), size_t(96 * 96 * 3));
    v.assign(10, 3.f);
    std::vector<float, HugePageAllocator<float>> w = v;
    w.resize(size_t(1) << 20);  // 4 MiB: moved into a large block
    EXPECT_TRUE(onHugePage(w.data()));
    EXPECT_EQ(w[9], 3.f);
    EXPECT_EQ(w[10], 0.f);
}
