#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "util/error.h"

namespace obscura {

glm::mat4 glToVulkanClip() {
    glm::mat4 c(1.0f);
    c[1][1] = -1.0f;
    c[2][2] = 0.5f;
    c[3][2] = 0.5f;
    return c;
}

glm::mat4 vulkanPerspective(float yfov, float aspect, float znear, float zfar) {
    if (zfar > 0) return glToVulkanClip() * glm::perspectiveRH_NO(yfov, aspect, znear, zfar);
    // glTF's infinite projection (glTF 2.0 spec, 3.10.3), in GL clip space.
    const float f = 1.0f / std::tan(yfov * 0.5f);
    glm::mat4 gl(0.0f);
    gl[0][0] = f / aspect;
    gl[1][1] = f;
    gl[2][2] = -1.0f;
    gl[2][3] = -1.0f;
    gl[3][2] = -2.0f * znear;
    return glToVulkanClip() * gl;
}

glm::mat4 vulkanOrthographic(float xmag, float ymag, float znear, float zfar) {
    return glToVulkanClip() * glm::orthoRH_NO(-xmag, xmag, -ymag, ymag, znear, zfar);
}

ViewSetup framingView(const scene::Scene& scene, float aspect, glm::vec3 fromDirection) {
    const glm::vec3 center = (scene.boundsMin + scene.boundsMax) * 0.5f;
    const float radius = std::max(glm::length(scene.boundsMax - scene.boundsMin) * 0.5f, 1e-3f);
    const float yfov = 0.8f;
    const float xfov = 2.0f * std::atan(std::tan(yfov * 0.5f) * aspect);
    const float distance = radius / std::sin(std::min(yfov, xfov) * 0.5f);
    const glm::vec3 dir = glm::normalize(fromDirection);
    const glm::vec3 eye = center + dir * distance;
    const glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    ViewSetup v;
    v.view = glm::lookAtRH(glm::dvec3(eye), glm::dvec3(center), glm::dvec3(up));
    v.projection =
        vulkanPerspective(yfov, aspect, std::max(distance - radius * 1.5f, distance * 1e-3f), distance + radius * 1.5f);
    return v;
}

ViewSetup cameraView(const scene::Scene& scene, int cameraIndex, float aspect) {
    if (cameraIndex >= int(scene.cameras.size()))
        throw InputError(scene.source.string() + ": --camera " + std::to_string(cameraIndex) + " does not exist (the scene has " +
                         std::to_string(scene.cameras.size()) + " camera node(s))");
    if (scene.cameras.empty()) return framingView(scene, aspect);
    const scene::Camera& cam = scene.cameras[size_t(std::max(cameraIndex, 0))];
    ViewSetup v;
    // Remove any scale on the camera node (glTF cameras should not be scaled) before inverting.
    glm::dmat4 world(cam.world);
    for (int c = 0; c < 3; ++c) world[c] = glm::dvec4(glm::normalize(glm::dvec3(world[c])), 0.0);
    v.view = glm::inverse(world);
    if (cam.type == scene::Camera::Type::Perspective) {
        v.projection = vulkanPerspective(cam.yfov, aspect, cam.znear, cam.zfar);
    } else {
        v.orthographic = true;
        v.projection = vulkanOrthographic(cam.ymag * aspect, cam.ymag, cam.znear, cam.zfar);
    }
    return v;
}

OutputSize outputSize(const scene::Scene& scene, int cameraIndex, std::optional<uint32_t> width, std::optional<uint32_t> height) {
    if (width && height) return {*width, *height};
    double aspect = 1.0;
    if (!scene.cameras.empty() && cameraIndex < int(scene.cameras.size())) {
        const scene::Camera& cam = scene.cameras[size_t(std::max(cameraIndex, 0))];
        if (cam.type == scene::Camera::Type::Perspective && cam.aspectRatio > 0) aspect = cam.aspectRatio;
    }
    auto side = [](double v) { return uint32_t(std::clamp(std::lround(v), 1L, 65536L)); };
    if (height) return {side(*height * aspect), *height};
    const uint32_t w = width ? *width : 1024;
    return {w, side(w / aspect)};
}

} // namespace obscura
