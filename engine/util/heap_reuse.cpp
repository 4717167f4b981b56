#include "util/heap_reuse.h"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace obscura {
namespace {
size_t reserveBytes = 0;
} // namespace

void configureHeapForFewPageFaults() {
#if defined(__GLIBC__)
    // Blocks up to 32 MiB (glibc's own ceiling for its dynamic threshold) come from the heap and
    // are reused; larger ones (say a 4096x4096 readback) are still mapped and unmapped each time.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    // Free memory at the top of a heap is returned only when more than 1 GiB of it has piled up.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    // The other threads keep arenas of their own (outside the reserve below): with one arena for
    // all, lavapipe's compute threads wait on its lock (a 6x512 cube map built in 46.6 ms instead
    // of 13.6).
    // Grow the heap once by 256 MiB of address space (an allocation with a large top pad) and
    // mark the grown part for huge pages; what the process allocates later comes from it. The
    // pad goes back to glibc's default (128 KiB) afterwards.
    constexpr uintptr_t kHugePage = 2u << 20;
    const uintptr_t before = reinterpret_cast<uintptr_t>(sbrk(0));
    mallopt(M_TOP_PAD, 256 << 20);
    void* volatile grow = malloc(1 << 20); // volatile: the compiler may not drop the pair
    free(grow);
    mallopt(M_TOP_PAD, 128 << 10);
    const uintptr_t after = reinterpret_cast<uintptr_t>(sbrk(0));
    const uintptr_t start = (before + kHugePage - 1) & ~(kHugePage - 1);
    if (after > start + kHugePage && madvise(reinterpret_cast<void*>(start), after - start, MADV_HUGEPAGE) == 0)
        reserveBytes = after - start;
#endif
}

size_t hugePageHeapReserveBytes() { return reserveBytes; }

} // namespace obscura
