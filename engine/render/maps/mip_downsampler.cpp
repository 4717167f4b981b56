#include "render/maps/mip_downsampler.h"

#include <algorithm>
#include <string>

#include "render/gpu_types.h"
#include "util/error.h"

namespace obscura {

struct MipDownsampler::Chain {
    const Image* image = nullptr;
    VkPipeline pipeline = VK_NULL_HANDLE;
    std::vector<Unique<VkImageView>> views; // one 2D-array view a level
    std::vector<DescriptorSet> sets;        // sets[l - 1]: level l - 1 sampled, level l written
};

namespace {
const char* glslFormat(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM: return "rgba8";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "rgba16f";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "rgba32f";
    default: return nullptr;
    }
}
} // namespace

MipDownsampler::MipDownsampler(VulkanContext& ctx, ShaderCompiler& compiler) : ctx_(ctx), compiler_(compiler) {
    setLayout_ = createDescriptorSetLayout(
        ctx, {{BINDING_MIP_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
              {BINDING_MIP_TARGET, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
    pipelineLayout_ = createPipelineLayout(ctx, {setLayout_}, 0, VK_SHADER_STAGE_COMPUTE_BIT);
    SamplerDesc desc;
    desc.useMips = false;
    desc.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    desc.wrapU = desc.wrapV = desc.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = createSampler(ctx, desc);
}

MipDownsampler::~MipDownsampler() = default;

bool MipDownsampler::supports(VulkanContext& ctx, VkFormat format) {
    if (!glslFormat(format)) return false;
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &props);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    return (props.optimalTilingFeatures & needed) == needed;
}

VkPipeline MipDownsampler::pipelineFor(VkFormat format) {
    if (auto it = pipelines_.find(format); it != pipelines_.end()) return it->second;
    const std::vector<uint32_t> spirv =
        compiler_.compile(ShaderStage::Compute, "mip_downsample.comp", {{"MAP_FORMAT", glslFormat(format)}});
    return pipelines_.emplace(format, createComputePipeline(ctx_, pipelineLayout_, spirv)).first->second;
}

int MipDownsampler::add(const Image& image) {
    if (!supports(ctx_, image.desc.format))
        throw DeviceError("mip downsampling: format " + std::to_string(int(image.desc.format)) +
                          " is not a storage format with linear filtering on this device");
    auto chain = std::make_unique<Chain>();
    chain->image = &image;
    chain->pipeline = pipelineFor(image.desc.format);
    const uint32_t levels = image.desc.mipLevels, layers = image.desc.layers;
    for (uint32_t l = 0; l < levels; ++l)
        chain->views.push_back(createImageView(ctx_, image.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY, image.desc.format,
                                               VK_IMAGE_ASPECT_COLOR_BIT, l, 1, 0, layers));
    for (uint32_t l = 1; l < levels; ++l) {
        DescriptorSet set = allocateDescriptorSet(
            ctx_, setLayout_, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
        writeImageDescriptor(ctx_, set, BINDING_MIP_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, chain->views[l - 1],
                             sampler_, VK_IMAGE_LAYOUT_GENERAL);
        writeImageDescriptor(ctx_, set, BINDING_MIP_TARGET, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, chain->views[l], VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL);
        chain->sets.push_back(std::move(set));
    }
    chains_.push_back(std::move(chain));
    return int(chains_.size()) - 1;
}

void MipDownsampler::record(VkCommandBuffer cmd, int handle) const {
    const Chain& chain = *chains_.at(size_t(handle));
    const Image& image = *chain.image;
    const uint32_t levels = image.desc.mipLevels;
    const VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    if (levels > 1) {
        // Level 0's writes become visible to the first tap; the levels below start undefined.
        memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        transitionImage(cmd, image,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, compute,
                         VK_ACCESS_2_MEMORY_READ_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                        1, levels - 1);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, chain.pipeline);
    }
    for (uint32_t l = 1; l < levels; ++l) {
        const uint32_t w = std::max(1u, image.desc.width >> l), h = std::max(1u, image.desc.height >> l);
        const VkDescriptorSet set = chain.sets[l - 1];
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0, 1, &set, 0, nullptr);
        vkCmdDispatch(cmd, (w + 7) / 8, (h + 7) / 8, image.desc.layers);
        memoryBarrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    transitionImage(cmd, image,
                    {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, compute,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_ACCESS_2_SHADER_READ_BIT});
}

} // namespace obscura
