#include "orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace obscura::view {

ViewSetup OrbitCamera::base(float aspect) const { return cameraView(*scene_, cameraIndex_, aspect); }

void OrbitCamera::reset(const scene::Scene& scene, int cameraIndex) {
    scene_ = &scene;
    cameraIndex_ = cameraIndex;
    moved_ = false;
    orthoScale_ = 1.0;
    const ViewSetup v = base(1.0f);
    cameraToWorld_ = glm::inverse(v.view);
    const glm::dvec3 center = glm::dvec3((scene.boundsMin + scene.boundsMax) * 0.5f);
    sceneRadius_ = std::max(0.5 * glm::length(glm::dvec3(scene.boundsMax - scene.boundsMin)), 1e-3);
    const glm::dvec3 eye(cameraToWorld_[3]);
    // The pivot: the point on the view axis nearest the scene's centre (never behind the eye).
    distance_ = std::max({glm::dot(center - eye, forward()), 0.5 * sceneRadius_, 1e-3});
    pivot_ = eye + forward() * distance_;
}

void OrbitCamera::orbit(double yawDegrees, double pitchDegrees) {
    const glm::dvec3 up(0, 1, 0);
    const glm::dvec3 right(cameraToWorld_[0]);
    glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), glm::radians(-yawDegrees), up);
    const glm::dmat4 pitched = glm::rotate(glm::dmat4(1.0), glm::radians(-pitchDegrees), right) * rotation;
    const glm::dvec3 newForward = glm::dvec3(pitched * glm::dvec4(forward(), 0.0));
    if (std::fabs(glm::dot(newForward, up)) < 0.995) rotation = pitched;
    const glm::dmat4 aroundPivot = glm::translate(glm::dmat4(1.0), pivot_) * rotation * glm::translate(glm::dmat4(1.0), -pivot_);
    cameraToWorld_ = aroundPivot * cameraToWorld_;
    moved_ = true;
}

void OrbitCamera::pan(double dxPixels, double dyPixels, double viewportHeight) {
    const ViewSetup v = base(1.0f);
    // |projection[1][1]| is 1/tan(yfov/2) (perspective) or 1/ymag (orthographic).
    const double p11 = std::max(std::fabs(double(v.projection[1][1])), 1e-6);
    const double worldHeight = v.orthographic ? 2.0 / p11 / orthoScale_ : 2.0 * distance_ / p11;
    const double perPixel = worldHeight / std::max(viewportHeight, 1.0);
    const glm::dvec3 offset =
        glm::dvec3(cameraToWorld_[0]) * (-dxPixels * perPixel) + glm::dvec3(cameraToWorld_[1]) * (dyPixels * perPixel);
    cameraToWorld_[3] += glm::dvec4(offset, 0.0);
    pivot_ += offset;
    moved_ = true;
}

void OrbitCamera::zoom(double factor) {
    factor = std::clamp(factor, 0.01, 100.0);
    if (base(1.0f).orthographic) {
        orthoScale_ /= factor;
    } else {
        distance_ = std::clamp(distance_ * factor, sceneRadius_ * 1e-3, sceneRadius_ * 1e3);
        cameraToWorld_[3] = glm::dvec4(pivot_ - forward() * distance_, 1.0);
    }
    moved_ = true;
}

ViewSetup OrbitCamera::view(float aspect) const {
    ViewSetup v = base(aspect);
    if (!moved_) return v;
    v.view = glm::inverse(cameraToWorld_);
    if (v.orthographic) {
        v.projection[0][0] *= float(orthoScale_);
        v.projection[1][1] *= float(orthoScale_);
    } else if (scene_->cameras.empty()) {
        // The framing's clip planes follow the bounds; keep them around the scene as the eye moves.
        const glm::dvec3 center = glm::dvec3((scene_->boundsMin + scene_->boundsMax) * 0.5f);
        const double d = glm::length(glm::dvec3(cameraToWorld_[3]) - center);
        v.projection = vulkanPerspective(0.8f, aspect, float(std::max(d - sceneRadius_ * 1.5, d * 1e-3 + 1e-4)),
                                         float(d + sceneRadius_ * 1.5));
    }
    return v;
}

} // namespace obscura::view
