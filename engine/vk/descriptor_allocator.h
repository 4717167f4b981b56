#pragma once
// Descriptor sets for every pass from one set of growable pools (after vkguide's
// DescriptorAllocatorGrowable): a set comes from the first pool with room for it, a new pool
// (each twice the last, up to a limit) is made when none has, and a set returns its descriptors
// to its pool when its owner destroys it.
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace obscura {

// Frees itself into its pool (vkFreeDescriptorSets) on destruction.
using DescriptorSet = Unique<VkDescriptorSet>;

class DescriptorAllocator {
public:
    explicit DescriptorAllocator(VkDevice device);
    ~DescriptorAllocator();
    DescriptorAllocator(const DescriptorAllocator&) = delete;
    DescriptorAllocator& operator=(const DescriptorAllocator&) = delete;

    // A set of `layout`, whose bindings hold `descriptors` (per type, the whole set: what a pool
    // must have left for it).
    DescriptorSet allocate(VkDescriptorSetLayout layout, const std::vector<VkDescriptorPoolSize>& descriptors);

    size_t poolCount() const;

private:
    struct Pool;
    Pool* poolFor(const std::vector<VkDescriptorPoolSize>& descriptors);
    void release(Pool* pool, VkDescriptorSet set, const std::vector<VkDescriptorPoolSize>& descriptors);

    VkDevice device_ = VK_NULL_HANDLE;
    mutable std::mutex mutex_;
    std::vector<std::unique_ptr<Pool>> pools_;
    uint32_t nextSets_;
};

} // namespace obscura
