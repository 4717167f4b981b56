#pragma once
// View and projection for a scene camera (or a framing of the scene's bounds when it has
// none). glTF view space is GL eye space; Vulkan's clip differences (Y down, depth 0..1)
// live only in the projection matrix.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura {

struct ViewSetup {
    glm::dmat4 view{1.0};       // world to eye, kept in double for far-from-origin geometry
    glm::mat4 projection{1.0f}; // eye to Vulkan clip space
    bool orthographic = false;
};

// cameraIndex -1: the scene's first camera, or a framing of the bounds if it has none.
// Throws InputError for a camera index that does not exist.
ViewSetup cameraView(const scene::Scene& scene, int cameraIndex, float aspect);
// Looks at the scene's bounds from direction `fromDirection` (world, towards the camera).
ViewSetup framingView(const scene::Scene& scene, float aspect, glm::vec3 fromDirection = {0, 0, 1});

// The output image's size (docs/scene-format.md): both sides given, they are used; otherwise
// the missing side follows the camera's aspectRatio (width / height), the width defaulting
// to 1024. A camera without aspectRatio (or no camera) gives a square image. cameraIndex as
// for cameraView. Each side is at least 1.
struct OutputSize {
    uint32_t width = 1024, height = 1024;
};
OutputSize outputSize(const scene::Scene& scene, int cameraIndex, std::optional<uint32_t> width, std::optional<uint32_t> height);

glm::mat4 vulkanPerspective(float yfov, float aspect, float znear, float zfar); // zfar 0: infinite
glm::mat4 vulkanOrthographic(float xmag, float ymag, float znear, float zfar);
// GL clip space (y up, z in -1..1) to Vulkan's (y down, z in 0..1).
glm::mat4 glToVulkanClip();

} // namespace obscura
