#pragma once
// The Phong map's own settings (OBSCURA_environment.phongMap; scene/maps/phong_map.cpp).
#include <glm/glm.hpp>

namespace obscura::scene {

struct PhongMapSettings {
    float shininess = 32.0f;
    glm::vec3 specular{1.0f};
};

} // namespace obscura::scene
