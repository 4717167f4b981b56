// Device memory suballocation (engine/vk/memory_allocator.h): more buffers and images than a
// device allows vkAllocateMemory calls, each in its own aligned range of a shared block, all
// usable; freed ranges reused; a resource of a block or more in a block of its own.
#include <algorithm>
#include <cstring>
#include <tuple>
#include <vector>

#include "support/test_gpu.h"
#include "vk/commands.h"
#include "vk/resources.h"

namespace obscura::test {
namespace {

class DeviceMemory : public GpuTest {};

// The spec guarantees at least 4096 live allocations; real GPUs allow exactly that (lavapipe
// reports far more, so the test holds the engine to the portable figure).
uint32_t portableAllocationLimit(const VulkanContext& ctx) { return std::min(ctx.limits().maxMemoryAllocationCount, 4096u); }

std::vector<uint8_t> pattern(size_t bytes, uint32_t seed) {
    std::vector<uint8_t> out(bytes);
    for (size_t i = 0; i < bytes; ++i) out[i] = uint8_t((i * 31u + seed * 7u + (seed >> 8)) & 0xff);
    return out;
}

// The bytes of `buffer` as the device sees them: copied by a transfer into a host-visible buffer.
std::vector<uint8_t> readBack(CommandRunner& runner, const Buffer& buffer) {
    Buffer host = createBuffer(runner.context(), buffer.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostVisible);
    runner.run([&](VkCommandBuffer cmd) {
        const VkBufferCopy copy{0, 0, buffer.size};
        vkCmdCopyBuffer(cmd, buffer.buffer, host.buffer, 1, &copy);
    });
    const auto* bytes = static_cast<const uint8_t*>(host.mapped);
    return {bytes, bytes + buffer.size};
}

TEST_F(DeviceMemory, MoreBuffersAndImagesThanTheDeviceAllowsAllocationsAllWork) {
    VulkanContext& ctx = context();
    const uint32_t limit = portableAllocationLimit(ctx);
    const size_t blocksBefore = ctx.memory().blockCount();
    const int64_t bytesBefore = ctx.allocatedBytes();
    // One vkAllocateMemory each, as before the suballocator, would be limit + 1000 of them.
    const uint32_t bufferCount = limit / 2 + 500, imageCount = limit / 2 + 500;
    ASSERT_GT(bufferCount + imageCount, limit);

    std::vector<Buffer> buffers;
    buffers.reserve(bufferCount);
    for (uint32_t i = 0; i < bufferCount; ++i)
        buffers.push_back(
            createBuffer(ctx, 64 + 16 * (i % 37),
                         VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                         i % 3 == 0 ? MemoryUse::HostVisible : MemoryUse::DeviceLocal));
    std::vector<Image> images;
    images.reserve(imageCount);
    for (uint32_t i = 0; i < imageCount; ++i) {
        ImageDesc desc;
        desc.width = desc.height = 4 + 4 * (i % 3);
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        images.push_back(createImage(ctx, desc));
    }
    const size_t blocks = ctx.memory().blockCount() - blocksBefore;
    EXPECT_LE(blocks, 8u) << "the " << bufferCount + imageCount << " resources should share a few blocks";
    EXPECT_LT(ctx.memory().blockCount(), limit);

    // Every range is aligned as its resource requires, and no two ranges of a block overlap.
    std::vector<std::tuple<VkDeviceMemory, VkDeviceSize, VkDeviceSize>> ranges;
    for (const Buffer& b : buffers) {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(ctx.device(), b.buffer, &req);
        EXPECT_EQ(b.memory.offset() % req.alignment, 0u);
        EXPECT_GE(b.memory.size(), req.size);
        ranges.emplace_back(b.memory.memory(), b.memory.offset(), b.memory.size());
    }
    for (const Image& image : images) {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(ctx.device(), image.image, &req);
        EXPECT_EQ(image.memory.offset() % req.alignment, 0u);
        ranges.emplace_back(image.memory.memory(), image.memory.offset(), image.memory.size());
    }
    std::sort(ranges.begin(), ranges.end());
    for (size_t i = 1; i < ranges.size(); ++i) {
        if (std::get<0>(ranges[i]) != std::get<0>(ranges[i - 1])) continue;
        ASSERT_LE(std::get<1>(ranges[i - 1]) + std::get<2>(ranges[i - 1]), std::get<1>(ranges[i])) << "ranges overlap";
    }

    // Every buffer gets its own bytes; a sample of them (first, last, and across the blocks) is
    // read back through the device, after all were written, so a shared range would show.
    CommandRunner runner(ctx);
    for (uint32_t i = 0; i < bufferCount; ++i) {
        const auto bytes = pattern(buffers[i].size, i);
        uploadBuffer(runner, buffers[i], bytes.data(), bytes.size());
    }
    for (uint32_t i : {0u, 1u, 2u, bufferCount / 3, bufferCount / 2, bufferCount - 2, bufferCount - 1})
        EXPECT_EQ(readBack(runner, buffers[i]), pattern(buffers[i].size, i)) << "buffer " << i;

    const uint32_t sampledImages[] = {0u, 1u, 2u, imageCount / 2, imageCount - 1};
    for (uint32_t i : sampledImages) {
        const Image& image = images[i];
        const auto texels = pattern(size_t(image.desc.width) * image.desc.height * 4, 1000 + i);
        uploadImage(runner, images[i], texels.data(), texels.size());
    }
    for (uint32_t i : sampledImages) {
        const Image& image = images[i];
        EXPECT_EQ(readImage(runner, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
                  pattern(size_t(image.desc.width) * image.desc.height * 4, 1000 + i))
            << "image " << i;
    }

    buffers.clear();
    images.clear();
    EXPECT_EQ(ctx.allocatedBytes(), bytesBefore) << "every range returned";
    EXPECT_LE(ctx.memory().blockCount(), blocksBefore + 2) << "emptied blocks are freed (one of each kind may stay)";
}

TEST_F(DeviceMemory, FreedRangesAreReused) {
    VulkanContext& ctx = context();
    std::vector<Buffer> keep; // a live neighbour, so the block is not emptied between rounds
    keep.push_back(createBuffer(ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal));
    size_t blocksAfterFirstRound = 0;
    for (int round = 0; round < 20; ++round) {
        std::vector<Buffer> buffers;
        for (int i = 0; i < 200; ++i)
            buffers.push_back(createBuffer(ctx, 1024 + 64 * i, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal));
        if (round == 0) blocksAfterFirstRound = ctx.memory().blockCount();
        EXPECT_EQ(ctx.memory().blockCount(), blocksAfterFirstRound) << "round " << round << " took a new block";
    }
}

TEST_F(DeviceMemory, ResourceOfHalfABlockOrMoreHasABlockOfItsOwn) {
    VulkanContext& ctx = context();
    const size_t blocksBefore = ctx.memory().blockCount();
    {
        Buffer big = createBuffer(ctx, ctx.memory().blockSize(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
        EXPECT_EQ(ctx.memory().blockCount(), blocksBefore + 1);
        EXPECT_EQ(big.memory.offset(), 0u);
    }
    EXPECT_EQ(ctx.memory().blockCount(), blocksBefore) << "a dedicated block is freed with its resource";
}

} // namespace
} // namespace obscura::test
