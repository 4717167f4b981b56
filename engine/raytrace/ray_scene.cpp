#include "raytrace/ray_scene.h"

#include <chrono>
#include <cstring>

#include "render/maps/map_passes.h"

namespace obscura::raytrace {

RayScene::RayScene(VulkanContext& ctx, const scene::Scene& scene, VkShaderStageFlags stages,
                   const std::vector<RtTriangle>* triangles)
    : ctx_(ctx), scene_(scene) {
    const auto start = std::chrono::steady_clock::now();
    bvh_ = triangles ? buildBvh(*triangles) : buildBvh(sceneTriangles(scene));
    buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Empty buffers are not allowed: an empty scene still gets one (unused) element.
    const size_t nodeBytes = std::max<size_t>(1, bvh_.nodes.size()) * sizeof(BvhNode);
    const size_t triangleBytes = std::max<size_t>(1, bvh_.triangles.size()) * sizeof(RtTriangle);
    const size_t headerBytes = sizeof(RtSceneHeader) + (scene.materials.size() + 1) * sizeof(glm::vec4);
    nodes_ = createBuffer(ctx, nodeBytes, usage, MemoryUse::HostVisible);
    triangles_ = createBuffer(ctx, triangleBytes, usage, MemoryUse::HostVisible);
    header_ = createBuffer(ctx, headerBytes, usage, MemoryUse::HostVisible);
    std::memset(nodes_.mapped, 0, nodeBytes);
    std::memset(triangles_.mapped, 0, triangleBytes);
    std::memcpy(nodes_.mapped, bvh_.nodes.data(), bvh_.nodes.size() * sizeof(BvhNode));
    std::memcpy(triangles_.mapped, bvh_.triangles.data(), bvh_.triangles.size() * sizeof(RtTriangle));
    auto* colors = reinterpret_cast<glm::vec4*>(static_cast<char*>(header_.mapped) + sizeof(RtSceneHeader));
    for (int m = -1; m < int(scene.materials.size()); ++m) colors[m + 1] = scene::materialOf(scene, m).baseColorFactor;
    update(ViewSetup{}, scene.lights);

    layout_ = createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, stages},
                                              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, stages},
                                              {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, stages}});
    set_ = allocateDescriptorSet(ctx, layout_, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3}});
    writeBufferDescriptor(ctx, set_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nodes_.buffer, 0, nodeBytes);
    writeBufferDescriptor(ctx, set_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, triangles_.buffer, 0, triangleBytes);
    writeBufferDescriptor(ctx, set_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, header_.buffer, 0, headerBytes);
}

void RayScene::update(const ViewSetup& view, const std::vector<scene::Light>& lights) {
    RtSceneHeader h;
    h.sunDirection = glm::vec4(skySunDirection(scene_), 0.0f);
    if (lights.empty()) { // the renderer's headlight: white, from the eye
        const glm::dmat3 eyeToWorld = glm::transpose(glm::dmat3(view.view));
        h.light = glm::vec4(glm::normalize(glm::vec3(eyeToWorld * glm::dvec3(0, 0, 1))), 0.0f);
        h.lightColor = glm::vec4(1.0f);
    } else {
        const scene::Light& l = lights.front();
        h.light = l.type == scene::Light::Type::Directional ? glm::vec4(glm::normalize(-l.direction), 0.0f)
                                                            : glm::vec4(l.position, 1.0f);
        h.lightColor = glm::vec4(l.color * l.intensity, 0.0f);
    }
    h.ambient = glm::vec4(0.1f, 0.1f, 0.1f, 0.0f); // the renderer's global ambient
    h.counts = glm::ivec4(int(bvh_.triangles.size()), 0, 0, 0);
    std::memcpy(header_.mapped, &h, sizeof(h));
}

} // namespace obscura::raytrace
