#pragma once
// The scene's geometry and textures on the device: one vertex and one index buffer for all
// primitives, textures with mips, glTF samplers as VkSamplers.
//
// A texture's image exists from its first request (its view can go into descriptor sets at
// once); its mip chain is built on the CPU on a thread of its own, beside whatever the caller
// does next (more materials, pipelines), and uploaded by finishUploads(), which must run before
// the device first samples it (FrameRenderer calls it before each frame's submission).
#include <array>
#include <future>
#include <map>
#include <memory>
#include <vector>

#include "image/mip_chain.h"
#include "render/render_plan.h"
#include "scene/scene.h"
#include "vk/commands.h"
#include "vk/resources.h"

namespace obscura {

struct DrawItem {
    uint32_t firstIndex = 0, indexCount = 0;
    int32_t vertexOffset = 0;
    int material = -1;
    int instance = 0;                              // Scene::instances index (the first of an instanced batch)
    uint32_t instanceCount = 1, firstInstance = 0; // elements of instanceBuffer()
    glm::vec3 localCenter{0};                      // for the front-to-back and back-to-front orders
    // Bounds in drawWorld()'s space: the primitive's, or for an instanced batch the union of its
    // instances' (for culling draws outside the view).
    glm::vec3 boundsMin{0}, boundsMax{0};
};

// The matrix a draw's modelView starts from: the node's, for an instanced batch (each
// instance's own transform comes from the instance buffer).
inline const glm::mat4& drawWorld(const scene::MeshInstance& instance) {
    return instance.batch >= 0 ? instance.nodeWorld : instance.world;
}

class GpuScene {
public:
    GpuScene(VulkanContext& ctx, CommandRunner& runner, const scene::Scene& scene, ColorMode color);

    VkBuffer vertexBuffer() const { return vertices_.buffer; }
    VkBuffer indexBuffer() const { return indices_.buffer; }
    VkBuffer instanceBuffer() const { return instanceData_.buffer; } // GpuInstance per instance
    uint32_t instancedDraws() const { return instancedDraws_; }      // draws with instanceCount > 1
    uint32_t instancesInInstancedDraws() const { return instancesInInstancedDraws_; }
    const std::vector<DrawItem>& draws() const { return draws_; }

    // Colour data is sRGB-decoded by the sampler in sRGB mode; data textures never are.
    const Image& texture2D(int imageIndex, bool colorData);
    const Image& cubeTexture(const std::array<int, 6>& faces, bool colorData, const std::string& where);
    VkSampler sampler(int glTFSampler); // -1: glTF's default (trilinear, repeat)
    VkSampler cubeSampler();            // a cubeTexture without sampler: clamp-to-edge, LINEAR, level 0 only
    // A 1x1 white texture for bindings a variant does not sample: lavapipe reads every
    // descriptor of a set, written or not, so none may be left empty.
    const Image& placeholder();
    VkSampler placeholderSampler() { return sampler(-1); }
    int64_t textureBytes() const;
    // Waits for the mip chains still being built and uploads them (one submission each); a
    // no-op when nothing is pending. The texel data of every texture requested so far is on the
    // device when it returns.
    void finishUploads();

private:
    struct TextureLevels {
        std::vector<uint8_t> bytes;  // every level, tightly packed
        std::vector<size_t> offsets; // of each level in bytes
    };
    // Every level of a chain as the bytes uploadImage copies.
    template <typename Texel> static TextureLevels levelsOf(MipChain<Texel> mips);
    struct PendingUpload {
        Image* image;
        std::future<TextureLevels> levels;
    };

    VulkanContext& ctx_;
    CommandRunner& runner_;
    const scene::Scene& scene_;
    ColorMode color_;
    Buffer vertices_, indices_, instanceData_;
    uint32_t instancedDraws_ = 0, instancesInInstancedDraws_ = 0;
    std::vector<DrawItem> draws_;
    std::map<std::pair<int, bool>, Image> textures_;
    std::map<std::pair<std::array<int, 6>, bool>, Image> cubes_;
    std::map<int, Unique<VkSampler>> samplers_;
    Unique<VkSampler> cubeSampler_;
    Image placeholder_;
    std::vector<PendingUpload> pending_; // last, so its futures are waited for before the images go
};

} // namespace obscura
