#pragma once
// The mips of generated maps, made by a compute pass of our own (shaders/mip_downsample.comp)
// instead of vkCmdBlitImage: lavapipe compiles its internal blit shaders with LLVM at the first
// blit of every process and Mesa's shader cache does not keep them (100+ ms), while this
// pipeline's JIT is kept by Mesa's on-disk cache like every other shader of ours.
#include <map>
#include <memory>
#include <vector>

#include "vk/commands.h"
#include "vk/pipelines.h"
#include "vk/resources.h"
#include "vk/shader_compiler.h"

namespace obscura {

class MipDownsampler {
public:
    MipDownsampler(VulkanContext& ctx, ShaderCompiler& compiler);
    ~MipDownsampler();

    // Whether images of this format can have their mips made here (storage and linear filtering).
    static bool supports(VulkanContext& ctx, VkFormat format);
    // Views and descriptor sets for every level of `image` (RGBA8, RGBA16F or RGBA32F; storage
    // and sampled usage; 2D or cube); the image must outlive the downsampler. Returns its handle.
    int add(const Image& image);
    // Fills levels 1.. of image `handle` from level 0, which must be in GENERAL after compute
    // writes; leaves every level SHADER_READ_ONLY_OPTIMAL.
    void record(VkCommandBuffer cmd, int handle) const;

private:
    struct Chain;
    VkPipeline pipelineFor(VkFormat format);
    VulkanContext& ctx_;
    ShaderCompiler& compiler_;
    Unique<VkDescriptorSetLayout> setLayout_;
    Unique<VkPipelineLayout> pipelineLayout_;
    Unique<VkSampler> sampler_; // linear, clamp to edge, level 0 of a one-level view
    std::map<VkFormat, Unique<VkPipeline>> pipelines_;
    std::vector<std::unique_ptr<Chain>> chains_;
};

} // namespace obscura
