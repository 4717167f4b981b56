#pragma once
// The C library's allocator told to keep freed memory for the next frame instead of handing it
// back to the kernel at once.
//
// lavapipe allocates its per-draw vertex and bin memory (and tinygltf its decoded buffers) with
// malloc and frees it within the frame. With glibc's defaults, blocks above the dynamic mmap
// threshold are unmapped on free and the top of the heap is trimmed, so the next frame touches
// fresh pages again: about 500 page faults a frame for an 18k-triangle scene at 1024x1024, and a
// page fault is expensive on a virtual machine. Keeping the memory makes steady frames, the
// viewer and batch runs fault-free; the process's peak RSS is unchanged in kind (what it kept
// was in use at the peak), only no longer shrinks after it. Call once, first thing in main().
namespace obscura {

void keepFreedHeapMemoryForReuse();

} // namespace obscura
