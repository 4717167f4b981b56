// shaders/raytrace.glsl on the device against its CPU twin (engine/raytrace/bvh.cpp): random
// rays and triangles, and the watertight cases, through shaders/raytrace_probe.comp.
#include <cstring>

#include <gtest/gtest.h>

#include "raytrace/bvh.h"
#include "raytrace/ray_scene.h"
#include "raytrace_test_data.h"
#include "support/test_gpu.h"
#include "vk/check.h"
#include "vk/pipelines.h"

namespace obscura::test {
namespace {

struct ProbeRay {
    glm::vec4 origin;    // w = tMin
    glm::vec4 direction; // w = tMax
};
struct ProbeHit {
    glm::vec4 baryT;
    glm::ivec4 triangle;
};

class RayTraceGpuTest : public GpuTest {
protected:
    // Traces `rays` through the triangles on the device; also returns the BVH it built.
    std::vector<ProbeHit> trace(const std::vector<raytrace::RtTriangle>& triangles, const std::vector<raytrace::Ray>& rays,
                                raytrace::Bvh& bvhOut, int skipNode = -1) {
        VulkanContext& ctx = context();
        scene::Scene s;
        s.source = "ray probe";
        raytrace::RayScene rayScene(ctx, s, VK_SHADER_STAGE_COMPUTE_BIT, &triangles);
        bvhOut = rayScene.bvh();
        auto probeLayout = createDescriptorSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}});
        auto layout = createPipelineLayout(ctx, {rayScene.layout(), probeLayout}, 16, VK_SHADER_STAGE_COMPUTE_BIT);
        auto pipeline = createComputePipeline(ctx, layout, compiler().compile(ShaderStage::Compute, "raytrace_probe.comp", {}));
        DescriptorSet ownedSet = allocateDescriptorSet(ctx, probeLayout, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
        VkDescriptorSet set = ownedSet;
        Buffer rayBuffer =
            createBuffer(ctx, rays.size() * sizeof(ProbeRay), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible);
        Buffer hitBuffer =
            createBuffer(ctx, rays.size() * sizeof(ProbeHit), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::HostVisible);
        auto* in = static_cast<ProbeRay*>(rayBuffer.mapped);
        for (size_t i = 0; i < rays.size(); ++i)
            in[i] = {glm::vec4(rays[i].origin, rays[i].tMin), glm::vec4(rays[i].direction, rays[i].tMax)};
        writeBufferDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, rayBuffer.buffer, 0, rayBuffer.size);
        writeBufferDescriptor(ctx, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, hitBuffer.buffer, 0, hitBuffer.size);
        CommandRunner runner(ctx);
        runner.run([&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            VkDescriptorSet sets[2] = {rayScene.set(), set};
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 2, sets, 0, nullptr);
            const glm::ivec4 push(int(rays.size()), skipNode, 0, 0);
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(cmd, uint32_t((rays.size() + 63) / 64), 1, 1);
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        std::vector<ProbeHit> out(rays.size());
        std::memcpy(out.data(), hitBuffer.mapped, out.size() * sizeof(ProbeHit));
        return out;
    }
    // How many of `rays` traced through the triangles on the device hit nothing.
    int misses(const std::vector<raytrace::RtTriangle>& triangles, const std::vector<raytrace::Ray>& rays) {
        raytrace::Bvh bvh;
        int missed = 0;
        for (const ProbeHit& h : trace(triangles, rays, bvh)) missed += h.triangle.x < 0 ? 1 : 0;
        return missed;
    }
};

TEST_F(RayTraceGpuTest, ClosestHitsMatchTheCpuTracerOnRandomRays) {
    const auto triangles = randomTriangles(3000, 7);
    const auto rays = randomRays(4000, 11);
    raytrace::Bvh bvh;
    const auto hits = trace(triangles, rays, bvh);
    int agree = 0, hitCount = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        const raytrace::Hit cpu = raytrace::traceClosest(bvh, rays[i]);
        const bool gpuHit = hits[i].triangle.x >= 0;
        ASSERT_EQ(gpuHit, bool(cpu)) << "ray " << i;
        if (!cpu) continue;
        hitCount++;
        EXPECT_NEAR(hits[i].baryT.w, cpu.t, 1e-5 * std::max(1.0f, cpu.t)) << "ray " << i;
        if (hits[i].triangle.x == cpu.triangle) {
            agree++;
            EXPECT_NEAR(hits[i].baryT.x, cpu.u, 1e-4);
            EXPECT_NEAR(hits[i].baryT.y, cpu.v, 1e-4);
        }
    }
    EXPECT_GT(hitCount, 1000);
    EXPECT_GE(agree, hitCount - 2); // only exact ties may pick another triangle
}

TEST_F(RayTraceGpuTest, SkippedNodeIsInvisible) {
    const auto triangles = randomTriangles(3000, 7);
    const auto rays = randomRays(2000, 13);
    raytrace::Bvh bvh;
    const auto hits = trace(triangles, rays, bvh, 2);
    for (size_t i = 0; i < rays.size(); ++i) {
        const raytrace::Hit cpu = raytrace::traceClosest(bvh, rays[i], 2);
        ASSERT_EQ(hits[i].triangle.x >= 0, bool(cpu));
        if (cpu) {
            EXPECT_NE(bvh.triangles[size_t(hits[i].triangle.x)].node, 2);
        }
    }
}

TEST_F(RayTraceGpuTest, NoRaySlipsThroughTheSharedEdgesOrVertexOfAFan) {
    const auto rays = fanRays();
    EXPECT_EQ(misses(fanTriangles(), rays), 0) << "of " << rays.size() << " rays through the fan's shared edges and centre";
}

TEST_F(RayTraceGpuTest, NoRaySlipsThroughTheSharedEdgesOfAGrid) {
    const auto rays = gridEdgeRays();
    EXPECT_EQ(misses(gridTriangles(), rays), 0) << "of " << rays.size() << " rays through the grid's shared edges and vertices";
}

} // namespace
} // namespace obscura::test
