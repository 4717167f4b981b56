#include "vk/descriptor_allocator.h"

#include <algorithm>
#include <map>

#include "vk/check.h"

namespace obscura {
namespace {

constexpr uint32_t kFirstPoolSets = 32;
constexpr uint32_t kMostPoolSets = 1024;
// Descriptors of each type a pool holds per set it can hold: more than any set of the engine
// needs on average (a material's set is the largest), so pools run out of sets first.
constexpr uint32_t kDescriptorsPerSet = 8;
constexpr VkDescriptorType kPoolTypes[] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                           VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                           VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE};

} // namespace

struct DescriptorAllocator::Pool {
    VkDescriptorPool pool = VK_NULL_HANDLE;
    uint32_t setsLeft = 0;
    std::map<VkDescriptorType, uint32_t> left; // descriptors of each type not yet in a set
    bool full = false;                         // the driver refused a set that the counts allowed (fragmented)

    bool fits(const std::vector<VkDescriptorPoolSize>& descriptors) const {
        if (full || setsLeft == 0) return false;
        for (const auto& d : descriptors) {
            auto it = left.find(d.type);
            if (it == left.end() || it->second < d.descriptorCount) return false;
        }
        return true;
    }
};

DescriptorAllocator::DescriptorAllocator(VkDevice device) : device_(device), nextSets_(kFirstPoolSets) {}

DescriptorAllocator::~DescriptorAllocator() {
    for (auto& pool : pools_) vkDestroyDescriptorPool(device_, pool->pool, nullptr);
}

DescriptorAllocator::Pool* DescriptorAllocator::poolFor(const std::vector<VkDescriptorPoolSize>& descriptors) {
    for (auto& pool : pools_)
        if (pool->fits(descriptors)) return pool.get();
    auto pool = std::make_unique<Pool>();
    pool->setsLeft = nextSets_;
    for (VkDescriptorType type : kPoolTypes) pool->left[type] = nextSets_ * kDescriptorsPerSet;
    for (const auto& d : descriptors) pool->left[d.type] = std::max(pool->left[d.type], d.descriptorCount);
    std::vector<VkDescriptorPoolSize> sizes;
    for (const auto& [type, count] : pool->left) sizes.push_back({type, count});
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = pool->setsLeft;
    info.poolSizeCount = uint32_t(sizes.size());
    info.pPoolSizes = sizes.data();
    VK_CHECK(vkCreateDescriptorPool(device_, &info, nullptr, &pool->pool));
    nextSets_ = std::min(nextSets_ * 2, kMostPoolSets);
    pools_.push_back(std::move(pool));
    return pools_.back().get();
}

DescriptorSet DescriptorAllocator::allocate(VkDescriptorSetLayout layout, const std::vector<VkDescriptorPoolSize>& descriptors) {
    std::lock_guard lock(mutex_);
    for (;;) {
        const size_t poolsBefore = pools_.size();
        Pool* pool = poolFor(descriptors);
        const bool fresh = pools_.size() != poolsBefore;
        VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        info.descriptorPool = pool->pool;
        info.descriptorSetCount = 1;
        info.pSetLayouts = &layout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        const VkResult result = vkAllocateDescriptorSets(device_, &info, &set);
        if (!fresh && (result == VK_ERROR_FRAGMENTED_POOL || result == VK_ERROR_OUT_OF_POOL_MEMORY)) {
            pool->full = true; // the counts said it fits: the pool is fragmented; try the next one
            continue;
        }
        VK_CHECK(result);
        pool->setsLeft--;
        for (const auto& d : descriptors) pool->left[d.type] -= d.descriptorCount;
        return DescriptorSet(set, [this, pool, descriptors](VkDescriptorSet s) { release(pool, s, descriptors); });
    }
}

void DescriptorAllocator::release(Pool* pool, VkDescriptorSet set, const std::vector<VkDescriptorPoolSize>& descriptors) {
    std::lock_guard lock(mutex_);
    vkFreeDescriptorSets(device_, pool->pool, 1, &set); // always VK_SUCCESS
    pool->setsLeft++;
    for (const auto& d : descriptors) pool->left[d.type] += d.descriptorCount;
    pool->full = false;
}

size_t DescriptorAllocator::poolCount() const {
    std::lock_guard lock(mutex_);
    return pools_.size();
}

} // namespace obscura
