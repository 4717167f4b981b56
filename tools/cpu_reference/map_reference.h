#pragma once
// Double-precision CPU twins of the map-building compute shaders (shaders/sky.glsl,
// map_common.glsl, sphere_map.comp, cube_map.comp, phong_map.comp, contour_stripes.comp,
// shading_table.glsl): the exact references the tests and the accuracy bench compare with.
#include <glm/glm.hpp>

#include "render/maps/cube_faces.h"

namespace obscura::reference {

glm::dvec3 skyColor(glm::dvec3 direction, glm::dvec3 sunDirection);
// Reflection (eye space) stored at sphere-map disc point (x, y); (0,0,-1) outside the disc.
glm::dvec3 sphereMapReflection(glm::dvec2 disc);
// Texel (i, j) of an N x N sphere map of the sky, k x k supersamples, for a view whose rotation
// takes eye to world by `eyeToWorld`.
glm::dvec3 sphereMapTexel(int i, int j, int N, int k, const glm::dmat3& eyeToWorld, glm::dvec3 sun);
// Direction through face coordinate (sc, tc) in [-1, 1] of cube face `face` (+X -X +Y -Y +Z -Z):
// the engine's, which its scene cube is drawn with.
using obscura::cubeDirection;
glm::dvec3 cubeMapTexel(int face, int i, int j, int N, int k, glm::dvec3 sun);
glm::dvec3 phongMapTexel(int i, int j, int N, int k, glm::dvec3 eyeLightDirection, glm::dvec3 specular, double shininess);
double contourStripeTexel(int i, int N, int k, double width);
// pow with the shaders' conventions (common_math.glsl safePow).
double safePow(double x, double n);
glm::dvec3 phongTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double n);
glm::dvec3 seeligerTable(double s, double t, glm::dvec3 ambient, glm::dvec3 diffuse);

} // namespace obscura::reference
