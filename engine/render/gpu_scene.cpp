#include "render/gpu_scene.h"

#include <cstring>
#include <limits>
#include <type_traits>

#include "image/mip_chain.h"
#include "render/gpu_types.h"
#include "render/normal_matrix.h"

#include "util/error.h"

namespace obscura {

namespace {
std::vector<size_t> levelOffsets(const std::vector<MipLevel>& levels) {
    std::vector<size_t> offsets;
    for (const MipLevel& l : levels) offsets.push_back(l.offset);
    return offsets;
}

// An instanced batch's bounds: the box around its primitive's box moved by each instance's
// transform (elements first .. first + count of the instance data).
void batchBounds(const std::vector<GpuInstance>& instances, uint32_t first, uint32_t count, DrawItem& d) {
    const glm::vec3 lo = d.boundsMin, hi = d.boundsMax;
    d.boundsMin = glm::vec3(std::numeric_limits<float>::max());
    d.boundsMax = glm::vec3(-std::numeric_limits<float>::max());
    for (uint32_t k = first; k < first + count; ++k)
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
            const glm::vec3 p(instances[k].local * glm::vec4(corner, 1.0f));
            d.boundsMin = glm::min(d.boundsMin, p);
            d.boundsMax = glm::max(d.boundsMax, p);
        }
}
} // namespace

template <typename Texel> GpuScene::TextureLevels GpuScene::levelsOf(MipChain<Texel> mips) {
    TextureLevels out;
    if constexpr (std::is_same_v<Texel, uint8_t>) {
        out.bytes = std::move(mips.data);
    } else {
        out.bytes.resize(mips.data.size() * sizeof(Texel));
        std::memcpy(out.bytes.data(), mips.data.data(), out.bytes.size());
    }
    out.offsets = levelOffsets(mips.levels);
    return out;
}

GpuScene::GpuScene(VulkanContext& ctx, CommandRunner& runner, const scene::Scene& scene, ColorMode color)
    : ctx_(ctx), runner_(runner), scene_(scene), color_(color) {
    // Every primitive of every mesh once; instances share them.
    std::vector<scene::Vertex> vertices;
    std::vector<uint32_t> indices;
    struct Range {
        uint32_t firstIndex, indexCount;
        int32_t vertexOffset;
    };
    std::vector<std::vector<Range>> ranges(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        for (const auto& prim : scene.meshes[m].primitives) {
            ranges[m].push_back({uint32_t(indices.size()), uint32_t(prim.indices.size()), int32_t(vertices.size())});
            vertices.insert(vertices.end(), prim.vertices.begin(), prim.vertices.end());
            indices.insert(indices.end(), prim.indices.begin(), prim.indices.end());
        }
    // Instance data: element 0 (identity) for ordinary nodes, then each instanced batch's
    // transforms; a batch is one draw per primitive with instanceCount elements.
    std::vector<GpuInstance> instanceData(1);
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const auto& inst = scene.instances[i];
        if (inst.batch >= 0 && size_t(inst.batch) != i) continue; // drawn with its batch's first
        uint32_t count = 1, first = 0;
        if (inst.batch >= 0) {
            first = uint32_t(instanceData.size());
            for (size_t k = i; k < scene.instances.size() && scene.instances[k].batch == inst.batch; ++k) {
                GpuInstance g;
                g.local = scene.instances[k].local;
                const glm::mat3 n(normalMatrixOf(glm::dmat3(g.local)));
                for (int c = 0; c < 3; ++c) g.normalColumns[c] = glm::vec4(n[c], 0);
                instanceData.push_back(g);
            }
            count = uint32_t(instanceData.size()) - first;
        }
        const auto& prims = scene.meshes[inst.mesh].primitives;
        for (size_t p = 0; p < prims.size(); ++p) {
            const Range& r = ranges[inst.mesh][p];
            DrawItem d{r.firstIndex, r.indexCount, r.vertexOffset, prims[p].material,
                       int(i),       count,        first,          (prims[p].boundsMin + prims[p].boundsMax) * 0.5f};
            d.boundsMin = prims[p].boundsMin;
            d.boundsMax = prims[p].boundsMax;
            if (inst.batch >= 0) batchBounds(instanceData, first, count, d);
            draws_.push_back(d);
            if (count > 1) {
                instancedDraws_++;
                instancesInInstancedDraws_ += count;
            }
        }
    }
    const size_t instanceBytes = instanceData.size() * sizeof(GpuInstance);
    instanceData_ = createBuffer(ctx, instanceBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUse::DeviceLocal);
    uploadBuffer(runner, instanceData_, instanceData.data(), instanceBytes);
    const size_t vbytes = vertices.size() * sizeof(scene::Vertex), ibytes = indices.size() * sizeof(uint32_t);
    vertices_ = createBuffer(
        ctx, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
        MemoryUse::DeviceLocal);
    indices_ = createBuffer(
        ctx, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
        MemoryUse::DeviceLocal);
    uploadBuffer(runner, vertices_, vertices.data(), vbytes);
    uploadBuffer(runner, indices_, indices.data(), ibytes);
}

const Image& GpuScene::texture2D(int imageIndex, bool colorData) {
    const bool srgb = colorData && color_ == ColorMode::Srgb;
    auto key = std::make_pair(imageIndex, srgb);
    if (auto it = textures_.find(key); it != textures_.end()) return it->second;
    const scene::Image& src = scene_.images.at(size_t(imageIndex));
    ImageDesc desc;
    desc.width = src.width;
    desc.height = src.height;
    desc.format = src.isHdr() ? VK_FORMAT_R32G32B32A32_SFLOAT : (srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM);
    desc.mipLevels = mipLevelCount(src.width, src.height);
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image& image = textures_.emplace(key, createImage(ctx_, desc)).first->second;
    const uint32_t levels = desc.mipLevels;
    const MipColorSpace space = srgb ? MipColorSpace::Srgb : MipColorSpace::Linear;
    // The source image lives in the scene, which outlives this GpuScene.
    pending_.push_back({&image, std::async(std::launch::async, [&src, levels, space] {
                            return src.isHdr()
                                       ? levelsOf(buildMipChain(src.rgba32f.data(), src.width, src.height, 1, levels))
                                       : levelsOf(buildMipChain(src.rgba8.data(), src.width, src.height, 1, levels, space));
                        })});
    return image;
}

const Image& GpuScene::cubeTexture(const std::array<int, 6>& faces, bool colorData, const std::string& where) {
    const bool srgb = colorData && color_ == ColorMode::Srgb;
    auto key = std::make_pair(faces, srgb);
    if (auto it = cubes_.find(key); it != cubes_.end()) return it->second;
    const scene::Image& first = scene_.images.at(size_t(faces[0]));
    const uint32_t size = first.width;
    std::vector<uint8_t> data;
    for (int f = 0; f < 6; ++f) {
        const scene::Image& img = scene_.images.at(size_t(faces[f]));
        if (img.width != size || img.height != size || img.isHdr())
            throw InputError(scene_.source.string() + ": " + where + ": cube face " + std::to_string(f) + " (images[" +
                             std::to_string(faces[f]) + "], " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                             ") must be an 8-bit square image of the same size as face 0 (" + std::to_string(size) + ")");
        data.insert(data.end(), img.rgba8.begin(), img.rgba8.end());
    }
    ImageDesc desc;
    desc.width = desc.height = size;
    desc.layers = 6;
    desc.cube = true;
    desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    desc.mipLevels = mipLevelCount(size, size);
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image& image = cubes_.emplace(key, createImage(ctx_, desc)).first->second;
    const uint32_t levels = desc.mipLevels;
    const MipColorSpace space = srgb ? MipColorSpace::Srgb : MipColorSpace::Linear;
    pending_.push_back({&image, std::async(std::launch::async, [faces = std::move(data), size, levels, space] {
                            return levelsOf(buildMipChain(faces.data(), size, size, 6, levels, space));
                        })});
    return image;
}

namespace {
VkSamplerAddressMode wrapMode(int gl) {
    switch (gl) {
    case 33071: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case 33648: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

// glTF's minFilter (GL's enums): NEAREST 9728 and LINEAR 9729 sample level 0 only; the four
// *_MIPMAP_* values (9984..9987) name the texel filter first, then the filter between levels.
// No value or another: LINEAR_MIPMAP_LINEAR.
void applyMinFilter(int gl, SamplerDesc& desc) {
    const bool nearestTexel = gl == 9728 || gl == 9984 || gl == 9986;
    desc.minFilter = nearestTexel ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    if (gl == 9728 || gl == 9729)
        desc.useMips = false;
    else
        desc.mipmapMode = gl == 9984 || gl == 9985 ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
}
} // namespace

VkSampler GpuScene::sampler(int index) {
    if (auto it = samplers_.find(index); it != samplers_.end()) return it->second;
    SamplerDesc desc;
    if (index >= 0) {
        const scene::Sampler& s = scene_.samplers.at(size_t(index));
        desc.magFilter = s.magFilter == 9728 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
        applyMinFilter(s.minFilter, desc);
        desc.wrapU = wrapMode(s.wrapS);
        desc.wrapV = wrapMode(s.wrapT);
    }
    return samplers_.emplace(index, createSampler(ctx_, desc)).first->second;
}

VkSampler GpuScene::cubeSampler() {
    if (!cubeSampler_) {
        SamplerDesc desc; // LINEAR, as a GL program that sets GL_LINEAR: no mip level is sampled
        desc.useMips = false;
        desc.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        desc.wrapU = desc.wrapV = desc.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        cubeSampler_ = createSampler(ctx_, desc);
    }
    return cubeSampler_;
}

const Image& GpuScene::placeholder() {
    if (!placeholder_.image) {
        ImageDesc desc;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        placeholder_ = createImage(ctx_, desc);
        const uint8_t white[4] = {255, 255, 255, 255};
        uploadImage(runner_, placeholder_, white, sizeof(white));
    }
    return placeholder_;
}

void GpuScene::finishUploads() {
    for (PendingUpload& p : pending_) {
        const TextureLevels levels = p.levels.get(); // rethrows what the build threw
        uploadImage(runner_, *p.image, levels.bytes.data(), levels.bytes.size(), levels.offsets);
    }
    pending_.clear();
}

int64_t GpuScene::textureBytes() const {
    int64_t total = 0;
    for (const auto& [k, img] : textures_) total += int64_t(img.bytes);
    for (const auto& [k, img] : cubes_) total += int64_t(img.bytes);
    return total;
}

} // namespace obscura
