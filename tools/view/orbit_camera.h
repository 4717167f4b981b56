#pragma once
// The viewer's camera: starts as one of the scene's cameras (or the framing of the bounds),
// then orbits, pans and zooms around a pivot in front of it. Until it is moved, view()
// returns exactly what obscura-render uses, so screenshots compare with offscreen renders.
#include <glm/glm.hpp>

#include "render/camera.h"
#include "scene/scene.h"

namespace obscura::view {

class OrbitCamera {
public:
    // cameraIndex -1: the scene's first camera (or the framing when it has none).
    void reset(const scene::Scene& scene, int cameraIndex);
    int cameraIndex() const { return cameraIndex_; }
    bool moved() const { return moved_; }

    // Degrees: yaw turns around the world's up axis (+y), pitch around the camera's right axis,
    // both through the pivot. Pitch stops short of the poles.
    void orbit(double yawDegrees, double pitchDegrees);
    // Moves camera and pivot in the view plane by a distance that makes the pivot follow the
    // cursor: dx, dy in pixels of a viewport viewportHeight pixels tall.
    void pan(double dxPixels, double dyPixels, double viewportHeight);
    // Multiplies the distance to the pivot (factor < 1: closer); orthographic cameras scale
    // their extent instead.
    void zoom(double factor);

    ViewSetup view(float aspect) const;
    glm::dvec3 pivot() const { return pivot_; }
    double distance() const { return distance_; }

private:
    glm::dvec3 forward() const { return -glm::dvec3(cameraToWorld_[2]); }
    ViewSetup base(float aspect) const;

    const scene::Scene* scene_ = nullptr;
    int cameraIndex_ = -1;
    bool moved_ = false;
    glm::dmat4 cameraToWorld_{1.0};
    glm::dvec3 pivot_{0.0};
    double distance_ = 1.0;
    double orthoScale_ = 1.0;
    double sceneRadius_ = 1.0;
};

} // namespace obscura::view
