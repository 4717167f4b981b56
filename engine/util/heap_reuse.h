#pragma once
// The C library's allocator set up for few page faults: freed memory is kept for the next
// frame, and the heap is backed by transparent huge pages where the kernel offers them.
//
// A page fault is expensive on a virtual machine (about 10 us for each 4 KiB page on the
// machine this was measured on: 16 MiB touched for the first time cost 40 ms, 1.4 ms in 2 MiB
// pages). lavapipe allocates device memory (render targets, textures, buffers) and its
// per-draw vertex and bin memory with malloc, and frees the latter within the frame.
//  - With glibc's defaults, blocks above the dynamic mmap threshold are unmapped on free and
//    the top of the heap is trimmed, so the next frame touches fresh pages again: about 500
//    page faults a frame for an 18k-triangle scene at 1024x1024. Keeping the memory makes
//    steady frames, the viewer and batch runs fault-free.
//  - The first touch of what a process allocates (a 1024x1024 target and its depth buffer are
//    8 MiB, 2048 faults) is paid once a process; in 2 MiB pages it is 512 times fewer faults.
//    The heap gets a reserve of address space marked MADV_HUGEPAGE that the main thread (which
//    allocates device memory: targets, textures, buffers) allocates from. The kernel setting "never" (/sys/kernel/mm/transparent_hugepage/enabled) turns
//    this off, "madvise" and "always" allow it; the reserve costs address space, not memory.
// Peak RSS grows a little (memory is resident in 2 MiB steps) and no longer shrinks after the
// peak. Call once, first thing in main(), before any thread starts.
#include <cstddef>

namespace obscura {

void configureHeapForFewPageFaults();

// How many bytes of address space the heap reserve marked for huge pages holds (0: none, as
// where the C library is not glibc or the kernel refused the reserve). For tests.
size_t hugePageHeapReserveBytes();

} // namespace obscura
