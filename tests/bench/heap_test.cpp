// The heap set-up every program makes first (engine/util/heap_reuse): counted in page faults,
// which the kernel reports exactly (getrusage), not in time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/resource.h>

#include "util/heap_reuse.h"

namespace {

constexpr size_t kBlock = size_t(16) << 20; // 4096 pages of 4 KiB, 8 of 2 MiB
constexpr long kSmallPages = long(kBlock >> 12);

long minorFaults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

// Writes every byte, in a way the compiler may not drop with the allocation.
void touch(char* p, size_t bytes, char value) {
    std::memset(p, value, bytes);
    asm volatile("" : : "r"(p) : "memory");
}

std::string hugePageSetting() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(in, line);
    return line;
}

} // namespace

TEST(HeapForFewPageFaults, AFreedBlockIsReusedWithoutNewFaults) {
    obscura::configureHeapForFewPageFaults();
    char* first = static_cast<char*>(std::malloc(kBlock));
    ASSERT_NE(first, nullptr);
    touch(first, kBlock, 1);
    std::free(first);
    const long before = minorFaults();
    char* second = static_cast<char*>(std::malloc(kBlock));
    ASSERT_NE(second, nullptr);
    touch(second, kBlock, 2);
    const long faults = minorFaults() - before;
    std::free(second);
    // With glibc's defaults the first block is mapped and unmapped on free, and the second is
    // fresh memory: one fault per 4 KiB page. Reused, none of its pages faults; a few others may.
    EXPECT_LT(faults, 64) << "a freed 16 MiB block was not reused: " << faults << " faults touching it again (" << kSmallPages
                          << " pages of 4 KiB)";
}

TEST(HeapForFewPageFaults, FreshHeapMemoryIsTouchedInHugePages) {
    const std::string setting = hugePageSetting();
    if (setting.find("[always]") == std::string::npos && setting.find("[madvise]") == std::string::npos)
        GTEST_SKIP() << "the kernel offers no transparent huge pages (transparent_hugepage/enabled: '" << setting << "')";
    obscura::configureHeapForFewPageFaults();
    ASSERT_GE(obscura::hugePageHeapReserveBytes(), size_t(64) << 20) << "no heap reserve marked for huge pages";
    const long before = minorFaults();
    char* block = static_cast<char*>(std::malloc(kBlock));
    ASSERT_NE(block, nullptr);
    touch(block, kBlock, 3);
    const long faults = minorFaults() - before;
    std::free(block);
    // In 2 MiB pages the block is at most 9 faults (8 pages, one more where it straddles); the
    // kernel falls back to 4 KiB pages for a huge page it cannot find free at once (seen here:
    // up to 700 faults in some runs). Without huge pages it is at least one fault per 4 KiB page:
    // half of that count separates the two.
    EXPECT_LT(faults, kSmallPages / 2) << faults << " faults for the first touch of 16 MiB of heap (" << kSmallPages
                                       << " in 4 KiB pages)";
}
