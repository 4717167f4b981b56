#pragma once
// Device memory in a few large blocks per memory type, each buffer and image placed at an
// aligned offset of one: a device allows only maxMemoryAllocationCount live vkAllocateMemory
// calls (4096 on most desktop GPUs), far fewer than a large scene's resources.
//
// Buffers (linear) and images (optimal tiling) never share a block, so bufferImageGranularity
// never applies between neighbours. A resource of half a block or more gets a block of its own
// (a dedicated allocation). A freed range is merged with its free neighbours and reused; a block
// left empty is freed, except one standard block per memory type and kind, kept for the next
// resource. Blocks of host-visible, coherent memory that hold buffers are mapped once for their
// lifetime, and each buffer's range is a pointer into that mapping.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

namespace obscura {

class MemoryAllocator;
struct MemoryBlock; // one vkAllocateMemory: memory_allocator.cpp

enum class ResourceKind { Buffer, Image };

// One resource's range of a block; destroying it (or moving another into it) returns the range.
class MemoryAllocation {
public:
    MemoryAllocation() = default;
    MemoryAllocation(const MemoryAllocation&) = delete;
    MemoryAllocation& operator=(const MemoryAllocation&) = delete;
    MemoryAllocation(MemoryAllocation&& other) noexcept { *this = std::move(other); }
    MemoryAllocation& operator=(MemoryAllocation&& other) noexcept;
    ~MemoryAllocation() { reset(); }

    void reset();
    VkDeviceMemory memory() const;
    VkDeviceSize offset() const { return offset_; }
    VkDeviceSize size() const { return size_; }
    // The range's host address where its block is mapped (host-visible, coherent buffers), else null.
    void* mapped() const;
    VkMemoryPropertyFlags flags() const;
    explicit operator bool() const { return block_ != nullptr; }

private:
    friend class MemoryAllocator;
    MemoryAllocation(MemoryAllocator* owner, MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size)
        : owner_(owner), block_(block), offset_(offset), size_(size) {}
    MemoryAllocator* owner_ = nullptr;
    MemoryBlock* block_ = nullptr;
    VkDeviceSize offset_ = 0;
    VkDeviceSize size_ = 0;
};

class MemoryAllocator {
public:
    static constexpr VkDeviceSize kDefaultBlockSize = VkDeviceSize(64) << 20;

    // `onChange` is told the bytes each resource takes and gives back (the context's count of
    // allocated bytes); `blockSize` is capped at the device's maxMemoryAllocationSize.
    MemoryAllocator(VkDevice device, VkPhysicalDevice physicalDevice, std::function<void(int64_t)> onChange,
                    VkDeviceSize blockSize = kDefaultBlockSize);
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // A range for a resource with requirements `req`, in the first memory type of
    // req.memoryTypeBits that has every flag of `wanted`. Throws DeviceError when the device
    // refuses a block.
    MemoryAllocation allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags wanted, ResourceKind kind);

    // Live vkAllocateMemory blocks (dedicated ones included) and ranges placed in them.
    size_t blockCount() const;
    size_t allocationCount() const;
    VkDeviceSize blockSize() const { return blockSize_; }

private:
    friend class MemoryAllocation;
    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags wanted) const;
    MemoryBlock* newBlock(uint32_t type, ResourceKind kind, VkDeviceSize size, bool dedicated);
    void release(MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size);
    void freeBlock(MemoryBlock* block);

    VkDevice device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::function<void(int64_t)> onChange_;
    VkDeviceSize blockSize_ = kDefaultBlockSize;
    mutable std::mutex mutex_;
    std::vector<std::unique_ptr<MemoryBlock>> blocks_;
    size_t allocations_ = 0;
};

} // namespace obscura
