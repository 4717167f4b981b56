#include "render/resource_limits.h"

#include "render/maps/map_kind.h"
#include "util/error.h"

namespace obscura {
namespace {

uint64_t mib(uint64_t bytes) { return (bytes + (uint64_t(1) << 20) - 1) >> 20; }

uint64_t texelBytes(scene::MapFormat format) {
    switch (format) {
    case scene::MapFormat::RGBA8: return 4;
    case scene::MapFormat::RGBA16F: return 8;
    case scene::MapFormat::RGBA32F: return 16;
    }
    return 16;
}

// A full mip chain adds at most a third.
uint64_t withMips(uint64_t bytes) { return bytes + bytes / 3; }

} // namespace

std::string ResourceEstimate::describe() const {
    return std::to_string(mib(total())) + " MiB (output target " + std::to_string(mib(target)) + ", images " +
           std::to_string(mib(images)) + ", generated maps " + std::to_string(mib(maps)) + ", geometry " +
           std::to_string(mib(geometry)) + ")";
}

ResourceEstimate estimateResources(const scene::Scene& scene, const RenderPlan& plan, uint32_t width, uint32_t height,
                                   uint32_t samples, bool floatTarget) {
    ResourceEstimate e;
    const uint64_t pixels = uint64_t(width) * height;
    const uint64_t colorBytes = floatTarget ? 16 : 4;
    e.target = pixels * colorBytes * 2 /* resolve target and readback staging */ + pixels * 4 * samples /* depth */;
    if (samples > 1) e.target += pixels * colorBytes * samples;
    for (const auto& image : scene.images) {
        const uint64_t bytes = uint64_t(image.width) * image.height * (image.isHdr() ? 16 : 4);
        e.images += withMips(bytes) + bytes;
    }
    for (const auto& map : plan.maps) {
        const MapKind::Shape shape = mapKindOf(map.kind).shape;
        const uint64_t texels = shape == MapKind::Shape::Row    ? uint64_t(map.size)
                                : shape == MapKind::Shape::Cube ? uint64_t(map.size) * map.size * 6
                                                                : uint64_t(map.size) * map.size;
        e.maps += withMips(texels * texelBytes(map.format));
    }
    for (const auto& mesh : scene.meshes)
        for (const auto& p : mesh.primitives) e.geometry += p.vertices.size() * sizeof(scene::Vertex) + p.indices.size() * 4;
    return e;
}

void checkMemoryBudget(const ResourceEstimate& estimate, uint64_t budgetBytes, const std::string& name) {
    if (estimate.total() > budgetBytes)
        throw InputError(name + ": the render needs about " + estimate.describe() + ", more than the memory budget of " +
                         std::to_string(mib(budgetBytes)) + " MiB (--memory-budget MB raises it)");
}

void checkDeviceLimits(const VkPhysicalDeviceLimits& limits, const scene::Scene& scene, const RenderPlan& plan, uint32_t width,
                       uint32_t height) {
    const uint32_t maxW = std::min(limits.maxFramebufferWidth, limits.maxImageDimension2D);
    const uint32_t maxH = std::min(limits.maxFramebufferHeight, limits.maxImageDimension2D);
    if (width == 0 || height == 0 || width > maxW || height > maxH)
        throw InputError(scene.source.string() + ": output size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is outside this device's limit of 1.." + std::to_string(maxW) + "x" + std::to_string(maxH));
    for (size_t i = 0; i < scene.images.size(); ++i) {
        const auto& image = scene.images[i];
        if (image.width > limits.maxImageDimension2D || image.height > limits.maxImageDimension2D)
            throw InputError(scene.source.string() + ": images[" + std::to_string(i) + "]: " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " exceeds this device's maxImageDimension2D " +
                             std::to_string(limits.maxImageDimension2D));
    }
    for (const auto& map : plan.maps) {
        const bool cube = mapKindOf(map.kind).shape == MapKind::Shape::Cube;
        const uint32_t limit = cube ? limits.maxImageDimensionCube : limits.maxImageDimension2D;
        if (map.size > limit)
            throw InputError(scene.source.string() + ": extensions.OBSCURA_environment." + map.name() + ".size " +
                             std::to_string(map.size) + " exceeds this device's " +
                             (cube ? "maxImageDimensionCube " : "maxImageDimension2D ") + std::to_string(limit));
    }
}

} // namespace obscura
