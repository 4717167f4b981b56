// Descriptor sets from the context's growable pools (engine/vk/descriptor_allocator.h): more
// sets than one pool holds, each usable; freed sets make room again, so no new pool is needed.
#include <vector>

#include "support/test_gpu.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace obscura::test {
namespace {

class DescriptorSets : public GpuTest {};

TEST_F(DescriptorSets, GrowPastOnePoolAndReuseFreedSets) {
    VulkanContext& ctx = context();
    const auto layout =
        createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT}});
    const std::vector<VkDescriptorPoolSize> counts = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                                                      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}};
    Buffer buffer = createBuffer(ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
    ImageDesc desc;
    desc.width = desc.height = 4;
    Image image = createImage(ctx, desc);
    const auto sampler = createSampler(ctx, {});

    const size_t poolsBefore = ctx.descriptors().poolCount();
    std::vector<DescriptorSet> sets;
    for (int i = 0; i < 3000; ++i) {
        sets.push_back(allocateDescriptorSet(ctx, layout, counts));
        ASSERT_TRUE(sets.back());
        writeBufferDescriptor(ctx, sets.back(), 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer.buffer, 0, 256);
        writeImageDescriptor(ctx, sets.back(), 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, image.view, sampler,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    const size_t pools = ctx.descriptors().poolCount();
    EXPECT_GT(pools, poolsBefore + 1) << "3000 sets should need more than one pool";
    EXPECT_LT(pools, poolsBefore + 10) << "pools grow, so a few hold them";

    sets.clear();
    for (int i = 0; i < 3000; ++i) sets.push_back(allocateDescriptorSet(ctx, layout, counts));
    EXPECT_EQ(ctx.descriptors().poolCount(), pools) << "freed sets are reused before a pool is added";
}

} // namespace
} // namespace obscura::test
