// Ray tracing the scene's triangles on any Vulkan device (lavapipe has no ray-query
// extension): a BVH flattened by engine/raytrace/bvh.cpp in storage buffers, traversed
// nearest child first, and the watertight ray-triangle test of Woop, Benthin and Wald,
// "Watertight Ray/Triangle Intersection" (JCGT 2(1), 2013). engine/raytrace/bvh.cpp holds the
// CPU twin. RT_SET picks the descriptor set (0 for compute passes, 2 in the mesh pipelines).
#ifndef OBSCURA_RAYTRACE_GLSL
#define OBSCURA_RAYTRACE_GLSL
#include "common_math.glsl"
#include "sky.glsl"

#ifndef RT_SET
#define RT_SET 0
#endif

struct BvhNode {
    vec3 boundsMin;
    int leftOrFirst; // interior: left child (right = left + 1); leaf: first triangle
    vec3 boundsMax;
    int count;       // 0: interior
};

struct RtTriangle {
    vec3 v0;
    int material; // glTF material, -1: default
    vec3 v1;
    int node;     // glTF node
    vec3 v2;
    int pad;
    vec4 n0, n1, n2; // world vertex normals
};

layout(set = RT_SET, binding = 0, std430) readonly buffer RtNodes { BvhNode rtNodes[]; };
layout(set = RT_SET, binding = 1, std430) readonly buffer RtTriangles { RtTriangle rtTriangles[]; };
layout(set = RT_SET, binding = 2, std430) readonly buffer RtScene {
    vec4 sunDirection;     // world, unit: the analytic sky's sun
    vec4 light;            // world; w = 0: unit direction towards the first light, w = 1: its position
    vec4 lightColor;       // rgb = colour * intensity
    vec4 ambient;          // rgb
    ivec4 counts;          // x = triangles
    vec4 materialColors[]; // linear base colour, indexed by material + 1
} rtScene;

struct RtHit {
    float t;
    vec3 bary; // weights of v0, v1, v2
    int triangle; // -1: miss
};

// Per-ray constants of the watertight test: the permutation (kx, ky, kz) making the largest
// direction component z, and the shear S.
struct RtRay {
    vec3 origin;
    vec3 direction;
    ivec3 k;
    vec3 S;
    vec3 inv;
};

RtRay rtMakeRay(vec3 origin, vec3 direction) {
    RtRay r;
    r.origin = origin;
    r.direction = direction;
    vec3 a = abs(direction);
    int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (direction[kz] < 0.0) { int s = kx; kx = ky; ky = s; }
    r.k = ivec3(kx, ky, kz);
    r.S = vec3(direction[kx] / direction[kz], direction[ky] / direction[kz], 1.0 / direction[kz]);
    // Zero (and denormal) components would give inf, and 0 * inf = NaN where the origin lies on
    // a box face; a huge finite inverse keeps the slab test conservative there.
    r.inv = vec3(abs(direction.x) > 1e-30 ? 1.0 / direction.x : 1e30, abs(direction.y) > 1e-30 ? 1.0 / direction.y : 1e30,
                 abs(direction.z) > 1e-30 ? 1.0 / direction.z : 1e30);
    return r;
}

// `precise` forbids fused multiply-adds: the edge functions of two triangles sharing an edge
// must be exact negatives of each other, which is what makes the test watertight.
bool rtIntersect(RtRay r, vec3 v0, vec3 v1, vec3 v2, float tMin, float tMax, out float t, out vec3 bary) {
    precise vec3 A = v0 - r.origin, B = v1 - r.origin, C = v2 - r.origin;
    precise float Ax = A[r.k.x] - r.S.x * A[r.k.z], Ay = A[r.k.y] - r.S.y * A[r.k.z];
    precise float Bx = B[r.k.x] - r.S.x * B[r.k.z], By = B[r.k.y] - r.S.y * B[r.k.z];
    precise float Cx = C[r.k.x] - r.S.x * C[r.k.z], Cy = C[r.k.y] - r.S.y * C[r.k.z];
    precise float U = Cx * By - Cy * Bx;
    precise float V = Ax * Cy - Ay * Cx;
    precise float W = Bx * Ay - By * Ax;
    t = 0.0;
    bary = vec3(0.0);
    if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0)) return false;
    precise float det = U + V + W;
    if (det == 0.0) return false;
    precise float T = U * (r.S.z * A[r.k.z]) + V * (r.S.z * B[r.k.z]) + W * (r.S.z * C[r.k.z]);
    t = T / det;
    if (!(t > tMin && t < tMax)) return false;
    bary = vec3(U, V, W) / det;
    return true;
}

// Slab test, the far distance widened by 1 + 2 gamma(3) (Ize, "Robust BVH ray traversal", 2013).
bool rtHitBox(BvhNode node, RtRay r, float tMin, float tMax, out float tEntry) {
    vec3 t0 = (node.boundsMin - r.origin) * r.inv, t1 = (node.boundsMax - r.origin) * r.inv;
    vec3 lo = min(t0, t1), hi = max(t0, t1);
    float tNear = max(max(lo.x, lo.y), max(lo.z, tMin));
    float tFar = min(min(hi.x, hi.y), min(hi.z, tMax)) * 1.0000004;
    tEntry = tNear;
    return tNear <= tFar;
}

// Closest hit with t in (tMin, tMax); triangles of glTF node skipNode (>= 0) are ignored.
RtHit rtTraceClosest(vec3 origin, vec3 direction, float tMin, float tMax, int skipNode) {
    RtHit best;
    best.t = tMax;
    best.bary = vec3(0.0);
    best.triangle = -1;
    if (rtScene.counts.x == 0) return best;
    RtRay r = rtMakeRay(origin, direction);
    int stack[64];
    int top = 0;
    float entry;
    if (!rtHitBox(rtNodes[0], r, tMin, best.t, entry)) return best;
    stack[top++] = 0;
    while (top > 0) {
        BvhNode node = rtNodes[stack[--top]];
        if (node.count > 0) {
            for (int i = node.leftOrFirst; i < node.leftOrFirst + node.count; ++i) {
                if (skipNode >= 0 && rtTriangles[i].node == skipNode) continue;
                float t;
                vec3 bary;
                if (rtIntersect(r, rtTriangles[i].v0, rtTriangles[i].v1, rtTriangles[i].v2, tMin, best.t, t, bary)) {
                    best.t = t;
                    best.bary = bary;
                    best.triangle = i;
                }
            }
            continue;
        }
        float e0, e1;
        bool h0 = rtHitBox(rtNodes[node.leftOrFirst], r, tMin, best.t, e0);
        bool h1 = rtHitBox(rtNodes[node.leftOrFirst + 1], r, tMin, best.t, e1);
        if (h0 && h1) {
            bool leftFirst = e0 <= e1;
            stack[top++] = leftFirst ? node.leftOrFirst + 1 : node.leftOrFirst;
            stack[top++] = leftFirst ? node.leftOrFirst : node.leftOrFirst + 1;
        } else if (h0) {
            stack[top++] = node.leftOrFirst;
        } else if (h1) {
            stack[top++] = node.leftOrFirst + 1;
        }
    }
    return best;
}

// The colour seen along a ray: at a hit, the hit material's base colour lit by the ambient
// term and a Lambert term of the first light (no shadows); a miss sees the analytic sky.
vec3 rtRadiance(vec3 origin, vec3 direction, int skipNode) {
    RtHit h = rtTraceClosest(origin, direction, 0.0, 3.4e38, skipNode);
    vec3 d = safeNormalize(direction, vec3(0.0, 0.0, -1.0));
    if (h.triangle < 0) return skyColor(d, rtScene.sunDirection.xyz);
    RtTriangle tri = rtTriangles[h.triangle];
    vec3 geometric = safeNormalize(cross(tri.v1 - tri.v0, tri.v2 - tri.v0), -d);
    vec3 n = safeNormalize(h.bary.x * tri.n0.xyz + h.bary.y * tri.n1.xyz + h.bary.z * tri.n2.xyz, geometric);
    if (dot(n, d) > 0.0) n = -n; // seen from behind: the side facing the ray (double-sided)
    vec3 p = origin + h.t * direction;
    vec3 L;
    float attenuation = 1.0;
    if (rtScene.light.w == 0.0) {
        L = rtScene.light.xyz;
    } else {
        vec3 toLight = rtScene.light.xyz - p;
        float d2 = max(dot(toLight, toLight), 1e-12);
        attenuation = 1.0 / d2;
        L = toLight * inversesqrt(d2);
    }
    vec3 base = rtScene.materialColors[tri.material + 1].rgb;
    return base * (rtScene.ambient.rgb + rtScene.lightColor.rgb * attenuation * max(dot(n, L), 0.0));
}

#endif
