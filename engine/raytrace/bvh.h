#pragma once
// A bounding-volume hierarchy over a scene's world-space triangles, built on the CPU (binned
// SAH, 16 bins on the axis of largest centroid spread; median splits below 32 triangles) and
// flattened for the GPU (shaders/raytrace.glsl reads the same layout), plus the watertight
// ray-triangle test of Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection" (JCGT
// 2013), as the CPU twin of the shader's.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace obscura::raytrace {

// std430 twins of shaders/raytrace.glsl's BvhNode and RtTriangle.
struct BvhNode {
    glm::vec3 boundsMin{0};
    int32_t leftOrFirst = 0; // interior: index of the left child (the right one follows it); leaf: first triangle
    glm::vec3 boundsMax{0};
    int32_t count = 0; // 0: interior node; > 0: a leaf with `count` triangles
};
static_assert(sizeof(BvhNode) == 32);

struct RtTriangle {
    glm::vec3 v0{0};
    int32_t material = -1; // glTF material index (-1: the default material)
    glm::vec3 v1{0};
    int32_t node = -1; // the glTF node the triangle belongs to (rays may skip one node)
    glm::vec3 v2{0};
    int32_t pad = 0;
    glm::vec4 n0{0}, n1{0}, n2{0}; // world-space vertex normals (xyz)
};
static_assert(sizeof(RtTriangle) == 96);

struct Bvh {
    std::vector<BvhNode> nodes;        // nodes[0] is the root
    std::vector<RtTriangle> triangles; // in leaf order
    int maxDepth = 0;
};

// Builds the hierarchy over `triangles` (copied into leaf order). Leaves hold at most
// `maxLeafSize` triangles; an empty input gives one empty leaf.
Bvh buildBvh(const std::vector<RtTriangle>& triangles, int maxLeafSize = 4);

// Every instance's primitives in world space (positions and normals), one RtTriangle each.
std::vector<RtTriangle> sceneTriangles(const scene::Scene& scene);

struct Ray {
    glm::vec3 origin{0};
    glm::vec3 direction{0, 0, -1}; // need not be unit; t is in units of it
    float tMin = 0.0f, tMax = 3.4e38f;
};

struct Hit {
    float t = 0;
    float u = 0, v = 0, w = 0; // barycentrics of v0, v1, v2 (sum 1)
    int triangle = -1;         // index into Bvh::triangles; -1: miss
    explicit operator bool() const { return triangle >= 0; }
};

// The watertight test: a hit when the ray passes through the triangle or any point of its
// closed boundary (edges and vertices count for every triangle that shares them), with t in
// (tMin, tMax). Double-sided.
bool intersectWatertight(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, Hit& hit);

// Closest hit through the hierarchy; triangles of node `skipNode` (>= 0) are ignored.
Hit traceClosest(const Bvh& bvh, const Ray& ray, int skipNode = -1);

} // namespace obscura::raytrace
