#include "texgen/texgen_probe.h"

#include <cstring>

#include "vk/commands.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace obscura::test {

ShaderDefines texgenDefines(const texgen::TexgenModes& modes) {
    const char* names[4] = {"TEXGEN_S", "TEXGEN_T", "TEXGEN_R", "TEXGEN_Q"};
    ShaderDefines d;
    for (int c = 0; c < 4; ++c)
        if (modes.mode[size_t(c)] != texgen::TexgenMode::None)
            d.push_back({names[c], std::to_string(int(modes.mode[size_t(c)]))});
    return d;
}

std::string describe(const texgen::TexgenModes& modes) {
    std::string out;
    const char* coords = "strq";
    for (int c = 0; c < 4; ++c) out += std::string(c ? " " : "") + coords[c] + "=" + scene::toString(modes.mode[size_t(c)]);
    return out;
}

std::vector<ProbeResult> runTexgenProbe(VulkanContext& ctx, ShaderCompiler& compiler, const texgen::TexgenModes& modes,
                                        const std::vector<ProbeVertex>& vertices) {
    const uint32_t count = uint32_t(vertices.size());
    if (count == 0) return {};
    const auto spirv = compiler.compile(ShaderStage::Compute, "texgen_probe.comp", texgenDefines(modes));

    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    Unique<VkDescriptorSetLayout> setLayout =
        createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs}});
    Unique<VkPipelineLayout> layout = createPipelineLayout(ctx, {setLayout.get()}, 16, cs);
    Unique<VkPipeline> pipeline = createComputePipeline(ctx, layout, spirv);
    DescriptorSet ownedSet = allocateDescriptorSet(ctx, setLayout, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
    VkDescriptorSet set = ownedSet;

    const VkDeviceSize inBytes = VkDeviceSize(count) * sizeof(ProbeVertex);
    const VkDeviceSize outBytes = VkDeviceSize(count) * sizeof(ProbeResult);
    Buffer input = createBuffer(ctx, inBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible);
    Buffer output = createBuffer(ctx, outBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible);
    std::memcpy(input.mapped, vertices.data(), inBytes);
    std::memset(output.mapped, 0xff, outBytes); // NaN everywhere: an unwritten result cannot pass
    // Lavapipe reads every descriptor of a set: both bindings are written.
    writeBufferDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, input.buffer, 0, inBytes);
    writeBufferDescriptor(ctx, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, output.buffer, 0, outBytes);

    CommandRunner runner(ctx);
    runner.run([&](VkCommandBuffer cmd) {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        const uint32_t push[4] = {count, 0, 0, 0};
        vkCmdPushConstants(cmd, layout, cs, 0, sizeof(push), push);
        vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<ProbeResult> results(count);
    std::memcpy(results.data(), output.mapped, outBytes);
    return results;
}

texgen::TexgenVertex referenceVertex(const ProbeVertex& v) {
    texgen::TexgenVertex r;
    r.objectPosition = glm::dvec4(v.objectPosition);
    r.eyePosition = glm::dvec4(v.eyePosition);
    r.eyeNormal = glm::dvec3(v.eyeNormal);
    r.texcoord = glm::dvec2(v.texcoord);
    return r;
}

texgen::TexgenPlanes referencePlanes(const ProbeVertex& v) {
    return {glm::dvec4(v.planes[0]), glm::dvec4(v.planes[1]), glm::dvec4(v.planes[2]), glm::dvec4(v.planes[3])};
}

} // namespace obscura::test
