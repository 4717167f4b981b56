#include "util/heap_reuse.h"

#include <malloc.h>

namespace obscura {

void keepFreedHeapMemoryForReuse() {
#if defined(__GLIBC__)
    // Blocks up to 32 MiB (glibc's own ceiling for its dynamic threshold) come from the heap and
    // are reused; larger ones (say a 4096x4096 readback) are still mapped and unmapped each time.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    // Free memory at the top of a heap is returned only when more than 1 GiB of it has piled up.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

} // namespace obscura
