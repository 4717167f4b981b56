#include "render/maps/cube_faces.h"

namespace obscura {

glm::dvec3 cubeDirection(int face, glm::dvec2 c) {
    switch (face) {
    case 0: return {1.0, -c.y, -c.x};
    case 1: return {-1.0, -c.y, c.x};
    case 2: return {c.x, 1.0, c.y};
    case 3: return {c.x, -1.0, -c.y};
    case 4: return {c.x, -c.y, 1.0};
    default: return {-c.x, -c.y, -1.0};
    }
}

} // namespace obscura
