// The game's calls that give freed memory back to the system do what they say (glibc):
// both were once compiled to nothing, because the test for glibc came before any header
// that defines it, and the soak's resident set grew while nobody could tell why.
#include "play/freed_memory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#include <unistd.h>
#endif

#include "../malloc_replaced.hpp"

namespace {

#if defined(__GLIBC__) && !defined(SW_MALLOC_REPLACED)

double residentMib() {
    std::ifstream statm("/proc/self/statm");
    unsigned long long size = 0, resident = 0;
    statm >> size >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

TEST(FreedMemory, LargeBlocksStayMappedOnTheirOwnAfterOneIsFreed) {
    // By default glibc raises its mmap threshold to the size of a mapped block once it is
    // freed, and blocks below that come from the heap from then on.
    sw::game::keepLargeBlocksOutOfTheHeap();
    void* large = std::malloc(8u << 20);
    ASSERT_NE(large, nullptr);
    std::free(large);
    const size_t mappedBefore = ::mallinfo2().hblks;
    void* block = std::malloc(1u << 20);
    ASSERT_NE(block, nullptr);
    EXPECT_EQ(::mallinfo2().hblks, mappedBefore + 1) << "a 1 MiB block after an 8 MiB one was freed came from the heap";
    std::free(block);
}

TEST(FreedMemory, FreePagesInsideTheHeapGoBackToTheSystem) {
    sw::game::keepLargeBlocksOutOfTheHeap();
    // 48 MiB in blocks below the mmap threshold, touched, with a block kept after each so
    // that nothing can be given back by trimming the heap's top alone.
    std::vector<void*> freed, kept;
    for (int i = 0; i < 768; ++i) {
        void* block = std::malloc(64u << 10);
        ASSERT_NE(block, nullptr);
        std::memset(block, 1, 64u << 10);
        freed.push_back(block);
        kept.push_back(std::malloc(64));
    }
    for (void* block : freed) std::free(block);
    const double before = residentMib();
    sw::game::returnFreedMemory();
    const double after = residentMib();
    for (void* block : kept) std::free(block);
    EXPECT_GT(before - after, 32.0) << "resident " << before << " MiB before, " << after << " MiB after";
}

#else

TEST(FreedMemory, LargeBlocksStayMappedOnTheirOwnAfterOneIsFreed) { GTEST_SKIP() << "glibc's malloc only"; }
TEST(FreedMemory, FreePagesInsideTheHeapGoBackToTheSystem) { GTEST_SKIP() << "glibc's malloc only"; }

#endif

} // namespace
