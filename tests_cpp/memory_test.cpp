// recycled_blocks: a freed big block comes back, pages and contents intact,
// to the next request it fits; the smallest that fits is taken and its
// surplus unmapped; at most kKeptBytes are kept, the oldest going first;
// IndexBuffer uses it (except in AddressSanitizer builds); threads share it.
#include <gtest/gtest.h>

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "openflipper/types/mesh_arrays.h"
#include "openflipper/memory/recycled_blocks.h"

using namespace of;
namespace rb = of::memory::recycled_blocks;

namespace {

constexpr size_t MiB = size_t(1) << 20;

// Whether [p, p + bytes) is mapped at all (mincore fails with ENOMEM on unmapped pages).
bool mapped(const void* p, size_t bytes) {
    std::vector<unsigned char> pages((bytes + 4095) / 4096);
    return ::mincore(const_cast<void*>(p), bytes, pages.data()) == 0 || errno != ENOMEM;
}

class RecycledBlocks : public ::testing::Test {
protected:
    void SetUp() override { rb::release_all(); }
    void TearDown() override { rb::release_all(); }
};

TEST_F(RecycledBlocks, AFreedBlockComesBackWithItsPages) {
    auto* p = static_cast<unsigned char*>(rb::take(5 * MiB));
    EXPECT_EQ(uintptr_t(p) % (2 * MiB), 0u);  // on huge-page boundaries
    for (size_t i = 0; i < 5 * MiB; ++i) p[i] = uint8_t(i * 7);
    rb::give_back(p, 5 * MiB);
    EXPECT_EQ(rb::kept_bytes(), 6 * MiB);  // whole huge pages
    auto* q = static_cast<unsigned char*>(rb::take(5 * MiB + 1));
    ASSERT_EQ(q, p);
    EXPECT_EQ(rb::kept_bytes(), 0u);
    size_t changed = 0;  // the same pages, not fresh (zeroed) ones
    for (size_t i = 0; i < 5 * MiB; ++i) changed += q[i] != uint8_t(i * 7);
    EXPECT_EQ(changed, 0u);
    rb::give_back(q, 5 * MiB + 1);
}

TEST_F(RecycledBlocks, TheSmallestThatFitsIsTakenItsSurplusUnmapped) {
    auto* small = static_cast<char*>(rb::take(4 * MiB));
    auto* big = static_cast<char*>(rb::take(10 * MiB));
    rb::give_back(big, 10 * MiB);
    rb::give_back(small, 4 * MiB);
    EXPECT_EQ(rb::kept_bytes(), 14 * MiB);
    EXPECT_EQ(rb::take(3 * MiB), small);
    EXPECT_EQ(rb::kept_bytes(), 10 * MiB);
    auto* mid = static_cast<char*>(rb::take(6 * MiB));
    EXPECT_EQ(mid, big);
    EXPECT_EQ(rb::kept_bytes(), 0u);
    EXPECT_TRUE(mapped(mid, 6 * MiB));
    EXPECT_FALSE(mapped(mid + 6 * MiB, 4 * MiB));
    std::memset(mid, 1, 6 * MiB);
    rb::give_back(mid, 6 * MiB);
    rb::give_back(small, 3 * MiB);  // 4 MiB rounded, as taken
    EXPECT_EQ(rb::kept_bytes(), 10 * MiB);
}

TEST_F(RecycledBlocks, AtMostTheCapIsKeptOldestFirst) {
    const size_t each = rb::kKeptBytes / 8;
    std::vector<void*> blocks;
    for (int i = 0; i < 9; ++i) blocks.push_back(rb::take(each));
    for (void* b : blocks) rb::give_back(b, each);
    EXPECT_EQ(rb::kept_bytes(), rb::kKeptBytes);
    EXPECT_FALSE(mapped(blocks[0], each));
    for (int i = 1; i < 9; ++i) EXPECT_TRUE(mapped(blocks[size_t(i)], each)) << i;

    void* huge = rb::take(rb::kKeptBytes + 1);  // never kept
    rb::give_back(huge, rb::kKeptBytes + 1);
    EXPECT_FALSE(mapped(huge, rb::kKeptBytes));
    EXPECT_EQ(rb::kept_bytes(), rb::kKeptBytes);
    rb::release_all();
    EXPECT_EQ(rb::kept_bytes(), 0u);
    EXPECT_FALSE(mapped(blocks[8], each));
}

TEST_F(RecycledBlocks, IndexBuffersRecycleBigBlocksOnly) {
    uintptr_t first = 0;  // an address only: the buffer is gone when it is compared
    {
        IndexBuffer small(1000, 5), big;
        big.resize(3 * MiB);  // 12 MiB
        first = uintptr_t(big.data());
        EXPECT_EQ(small.size() + big.size(), 1000 + 3 * MiB);
    }
    EXPECT_EQ(rb::kept_bytes(), rb::kEnabled ? 12 * MiB : 0u);  // not the small one
    {
        IndexBuffer again;
        again.resize(3 * MiB);
        if (rb::kEnabled) {
            EXPECT_EQ(uintptr_t(again.data()), first);  // the same warm block
        }
        EXPECT_EQ(rb::kept_bytes(), 0u);  // taken (or, under AddressSanitizer, never kept)
    }
    EXPECT_EQ(rb::kept_bytes(), rb::kEnabled ? 12 * MiB : 0u);
}

TEST_F(RecycledBlocks, ThreadsShareTheKeptBlocks) {
    std::vector<std::thread> threads;
    std::vector<int> wrong(4, 0);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([t, &wrong] {
            std::mt19937 rng{uint32_t(t)};
            for (int i = 0; i < 200; ++i) {
                const size_t bytes = (2 + rng() % 30) * MiB + rng() % 4096;
                auto* p = static_cast<unsigned char*>(rb::take(bytes));
                p[0] = p[bytes / 2] = p[bytes - 1] = uint8_t(t + 1);
                std::this_thread::yield();
                wrong[size_t(t)] += p[0] != t + 1 || p[bytes / 2] != t + 1 || p[bytes - 1] != t + 1;
                rb::give_back(p, bytes);
            }
        });
    for (auto& th : threads) th.join();
    EXPECT_EQ(wrong, std::vector<int>(4, 0));  // no block was handed to two threads at once
    EXPECT_LE(rb::kept_bytes(), rb::kKeptBytes);
}

}  // namespace
