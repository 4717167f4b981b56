#include "raytrace/ray_traced_cube.h"

#include <chrono>

namespace obscura::raytrace {

RayTracedCube::RayTracedCube(VulkanContext& ctx, ShaderCompiler& compiler, RayScene& rayScene, uint32_t size)
    : rayScene_(rayScene), size_(size), timer_(ctx, 1) {
    ImageDesc desc;
    desc.width = desc.height = size;
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    desc.layers = 6;
    desc.cube = true;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    cube_ = createImage(ctx, desc);
    storageView_ =
        createImageView(ctx, cube_.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY, desc.format, VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6);
    outputLayout_ = createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
    layout_ = createPipelineLayout(ctx, {rayScene.layout(), outputLayout_}, 32, VK_SHADER_STAGE_COMPUTE_BIT);
    pipeline_ = createComputePipeline(ctx, layout_, compiler.compile(ShaderStage::Compute, "raytrace_cube.comp", {}));
    set_ = allocateDescriptorSet(ctx, outputLayout_, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
    writeImageDescriptor(ctx, set_, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, storageView_, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
}

double RayTracedCube::build(CommandRunner& runner, glm::vec3 origin, int skipNode) {
    const auto start = std::chrono::steady_clock::now();
    runner.run([&](VkCommandBuffer cmd) {
        timer_.reset(cmd);
        timer_.begin(cmd, 0);
        transitionImage(cmd, cube_,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_MEMORY_READ_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
        VkDescriptorSet sets[2] = {rayScene_.set(), set_};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 2, sets, 0, nullptr);
        struct {
            glm::vec4 origin;
            glm::ivec4 sizes;
        } push{glm::vec4(origin, 1.0f), glm::ivec4(int(size_), skipNode, 0, 0)};
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (size_ + 7) / 8, (size_ + 7) / 8, 6);
        transitionImage(cmd, cube_,
                        {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        timer_.end(cmd, 0);
    });
    const double ms = timer_.ms(0);
    return ms >= 0 ? ms : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace obscura::raytrace
