#include "vk/memory_allocator.h"

#include <algorithm>
#include <map>
#include <string>

#include "vk/check.h"
#include "vk/fault_injection.h"

namespace obscura {

struct MemoryBlock {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    uint32_t type = 0;
    VkMemoryPropertyFlags flags = 0;
    ResourceKind kind = ResourceKind::Buffer;
    bool dedicated = false;
    void* mapped = nullptr;
    std::map<VkDeviceSize, VkDeviceSize> free; // offset -> size, never two adjacent
    size_t ranges = 0;                         // ranges handed out and not yet returned
};

namespace {

constexpr VkMemoryPropertyFlags kHostCoherent = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

// First fit: the lowest offset in `block` where `size` bytes aligned to `alignment` fit, taken
// out of the free list; false when none does.
bool take(MemoryBlock& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset) {
    for (auto it = block.free.begin(); it != block.free.end(); ++it) {
        const VkDeviceSize start = it->first, end = it->first + it->second;
        const VkDeviceSize aligned = alignUp(start, alignment);
        if (aligned + size > end) continue;
        block.free.erase(it);
        if (aligned > start) block.free.emplace(start, aligned - start);
        if (aligned + size < end) block.free.emplace(aligned + size, end - (aligned + size));
        offset = aligned;
        return true;
    }
    return false;
}

// Returns [offset, offset + size) to the free list, merged with the free ranges on either side.
void give(MemoryBlock& block, VkDeviceSize offset, VkDeviceSize size) {
    auto next = block.free.lower_bound(offset);
    if (next != block.free.end() && next->first == offset + size) {
        size += next->second;
        next = block.free.erase(next);
    }
    if (next != block.free.begin()) {
        auto prev = std::prev(next);
        if (prev->first + prev->second == offset) {
            prev->second += size;
            return;
        }
    }
    block.free.emplace(offset, size);
}

} // namespace

MemoryAllocation& MemoryAllocation::operator=(MemoryAllocation&& other) noexcept {
    if (this != &other) {
        reset();
        owner_ = std::exchange(other.owner_, nullptr);
        block_ = std::exchange(other.block_, nullptr);
        offset_ = std::exchange(other.offset_, 0);
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

void MemoryAllocation::reset() {
    if (block_) owner_->release(block_, offset_, size_);
    owner_ = nullptr;
    block_ = nullptr;
    offset_ = size_ = 0;
}

VkDeviceMemory MemoryAllocation::memory() const { return block_ ? block_->memory : VK_NULL_HANDLE; }

void* MemoryAllocation::mapped() const {
    return block_ && block_->mapped ? static_cast<char*>(block_->mapped) + offset_ : nullptr;
}

VkMemoryPropertyFlags MemoryAllocation::flags() const { return block_ ? block_->flags : 0; }

MemoryAllocator::MemoryAllocator(VkDevice device, VkPhysicalDevice physicalDevice, std::function<void(int64_t)> onChange,
                                 VkDeviceSize blockSize)
    : device_(device), onChange_(std::move(onChange)), blockSize_(blockSize) {
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &properties_);
    VkPhysicalDeviceMaintenance3Properties maintenance3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &maintenance3;
    vkGetPhysicalDeviceProperties2(physicalDevice, &properties);
    if (maintenance3.maxMemoryAllocationSize > 0) blockSize_ = std::min(blockSize_, maintenance3.maxMemoryAllocationSize);
}

MemoryAllocator::~MemoryAllocator() {
    // Every resource is gone by now (the context outlives them); what is left are kept blocks.
    for (auto& block : blocks_) {
        if (block->mapped) vkUnmapMemory(device_, block->memory);
        vkFreeMemory(device_, block->memory, nullptr);
    }
}

uint32_t MemoryAllocator::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags wanted) const {
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    throw DeviceError("no memory type with the wanted properties (flags " + std::to_string(wanted) + ")");
}

MemoryBlock* MemoryAllocator::newBlock(uint32_t type, ResourceKind kind, VkDeviceSize size, bool dedicated) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(device_, &info, nullptr, &memory));
    auto block = std::make_unique<MemoryBlock>();
    block->memory = memory;
    block->size = size;
    block->type = type;
    block->flags = properties_.memoryTypes[type].propertyFlags;
    block->kind = kind;
    block->dedicated = dedicated;
    block->free.emplace(0, size);
    // Mapped whenever the host sees the memory coherently: host-visible buffers, and device-local
    // memory that is host-visible too (lavapipe's only memory type, integrated GPUs'), which
    // uploadBuffer then writes directly, without a staging buffer, a copy command and a wait.
    if (kind == ResourceKind::Buffer && (block->flags & kHostCoherent) == kHostCoherent) {
        const VkResult mapped = vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &block->mapped);
        if (mapped != VK_SUCCESS) {
            vkFreeMemory(device_, memory, nullptr);
            VK_CHECK(mapped);
        }
    }
    blocks_.push_back(std::move(block));
    return blocks_.back().get();
}

MemoryAllocation MemoryAllocator::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags wanted, ResourceKind kind) {
    // Each resource's allocation is where tests make the device run out of memory (fault_injection.h),
    // whether or not it would take a new block.
    if (const VkResult fault = injectedFault(VulkanCall::Allocation); fault != VK_SUCCESS)
        throwVulkanError("vkAllocateMemory", fault, __FILE__, __LINE__);
    const uint32_t type = findMemoryType(req.memoryTypeBits, wanted);
    const VkDeviceSize size = std::max<VkDeviceSize>(req.size, 1);
    std::lock_guard lock(mutex_);
    MemoryBlock* block = nullptr;
    VkDeviceSize offset = 0;
    if (size >= blockSize_ / 2) {
        block = newBlock(type, kind, size, true);
        take(*block, size, 1, offset);
    } else {
        for (auto& candidate : blocks_)
            if (!candidate->dedicated && candidate->type == type && candidate->kind == kind &&
                take(*candidate, size, req.alignment, offset)) {
                block = candidate.get();
                break;
            }
        if (!block) {
            block = newBlock(type, kind, blockSize_, false);
            take(*block, size, req.alignment, offset);
        }
    }
    block->ranges++;
    allocations_++;
    if (onChange_) onChange_(int64_t(size));
    return MemoryAllocation(this, block, offset, size);
}

void MemoryAllocator::release(MemoryBlock* block, VkDeviceSize offset, VkDeviceSize size) {
    std::lock_guard lock(mutex_);
    give(*block, offset, size);
    block->ranges--;
    allocations_--;
    if (onChange_) onChange_(-int64_t(size));
    if (block->ranges > 0) return;
    // Empty: a dedicated block goes; a standard one stays when it is the only empty one of its
    // memory type and kind, so a resource freed and made again does not free and allocate a block.
    bool anotherEmpty = false;
    for (const auto& other : blocks_)
        if (other.get() != block && !other->dedicated && other->ranges == 0 && other->type == block->type &&
            other->kind == block->kind)
            anotherEmpty = true;
    if (block->dedicated || anotherEmpty) freeBlock(block);
}

void MemoryAllocator::freeBlock(MemoryBlock* block) {
    if (block->mapped) vkUnmapMemory(device_, block->memory);
    vkFreeMemory(device_, block->memory, nullptr);
    std::erase_if(blocks_, [block](const std::unique_ptr<MemoryBlock>& b) { return b.get() == block; });
}

size_t MemoryAllocator::blockCount() const {
    std::lock_guard lock(mutex_);
    return blocks_.size();
}

size_t MemoryAllocator::allocationCount() const {
    std::lock_guard lock(mutex_);
    return allocations_;
}

} // namespace obscura
