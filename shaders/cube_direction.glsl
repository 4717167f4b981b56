// Direction of face coordinate (sc, tc) in [-1, 1] on cube `face` (Vulkan spec, "Cube Map Face
// Selection"; faces +X, -X, +Y, -Y, +Z, -Z), shared by cube_map.comp and raytrace_cube.comp;
// engine/render/maps/cube_faces.cpp cubeDirection is its CPU twin.
#ifndef OBSCURA_CUBE_DIRECTION_GLSL
#define OBSCURA_CUBE_DIRECTION_GLSL
vec3 cubeDirection(int face, vec2 c) {
    if (face == 0) return vec3(1.0, -c.y, -c.x);
    if (face == 1) return vec3(-1.0, -c.y, c.x);
    if (face == 2) return vec3(c.x, 1.0, c.y);
    if (face == 3) return vec3(c.x, -1.0, -c.y);
    if (face == 4) return vec3(c.x, -c.y, 1.0);
    return vec3(-c.x, -c.y, -1.0);
}
#endif
