#include "raytrace/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace obscura::raytrace {
namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    float area() const {
        const glm::vec3 e = hi - lo;
        return (e.x < 0 || e.y < 0 || e.z < 0) ? 0.0f : e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

constexpr int kBins = 16;
// Deeper nodes become leaves whatever their size, so traversal stacks of 64 entries suffice
// (the shader's too).
constexpr int kMaxDepth = 48;
constexpr uint32_t kSmallNode = 32;

// The build moves these compact records (sequential memory), not indices into the triangles.
struct Prim {
    Box box;
    glm::vec3 centroid;
    uint32_t index;
};

// A node still to be made: its primitives prims[first, first + count), their bounds and the
// bounds of their centroids.
struct BuildTask {
    int node;
    uint32_t first, count;
    int depth;
    Box bounds, centroids;
};

// Where a node's primitives divide: [first, mid) go left, [mid, end) right.
struct Split {
    uint32_t mid = 0;
    Box leftBounds, leftCentroids, rightBounds, rightCentroids;
};

struct Bin {
    Box box, centroids;
    uint32_t count = 0;
};

std::vector<Prim> primitivesOf(const std::vector<RtTriangle>& triangles, Box& bounds, Box& centroids) {
    std::vector<Prim> prims(triangles.size());
    for (size_t i = 0; i < triangles.size(); ++i) {
        Prim& p = prims[i];
        p.box.grow(triangles[i].v0);
        p.box.grow(triangles[i].v1);
        p.box.grow(triangles[i].v2);
        p.centroid = (p.box.lo + p.box.hi) * 0.5f;
        p.index = uint32_t(i);
        bounds.grow(p.box);
        centroids.grow(p.centroid);
    }
    return prims;
}

void boundsOf(const std::vector<Prim>& prims, uint32_t first, uint32_t last, Box& bounds, Box& centroids) {
    for (uint32_t i = first; i < last; ++i) {
        bounds.grow(prims[i].box);
        centroids.grow(prims[i].centroid);
    }
}

// The median along `axis` (placed by nth_element when `order`), and the two halves' bounds.
Split medianSplit(std::vector<Prim>& prims, const BuildTask& task, int axis, bool order) {
    Split split;
    const uint32_t end = task.first + task.count;
    split.mid = task.first + task.count / 2;
    if (order)
        std::nth_element(prims.begin() + task.first, prims.begin() + split.mid, prims.begin() + end,
                         [axis](const Prim& p, const Prim& q) { return p.centroid[axis] < q.centroid[axis]; });
    boundsOf(prims, task.first, split.mid, split.leftBounds, split.leftCentroids);
    boundsOf(prims, split.mid, end, split.rightBounds, split.rightCentroids);
    return split;
}

// The bin boundary of least surface-area cost: bins [0, k) go left. -1 when every split leaves
// one side empty (one bin holds everything).
int cheapestBinSplit(const Bin (&bins)[kBins]) {
    float leftArea[kBins - 1];
    uint32_t leftCount[kBins - 1];
    Box acc;
    uint32_t cnt = 0;
    for (int k = 0; k < kBins - 1; ++k) {
        acc.grow(bins[k].box);
        cnt += bins[k].count;
        leftArea[k] = acc.area();
        leftCount[k] = cnt;
    }
    float bestCost = std::numeric_limits<float>::max();
    int bestSplit = -1;
    acc = Box();
    cnt = 0;
    for (int k = kBins - 1; k > 0; --k) {
        acc.grow(bins[k].box);
        cnt += bins[k].count;
        const float cost = leftArea[k - 1] * float(leftCount[k - 1]) + acc.area() * float(cnt);
        if (leftCount[k - 1] > 0 && cnt > 0 && cost < bestCost) {
            bestCost = cost;
            bestSplit = k;
        }
    }
    return bestSplit;
}

// Binned SAH on `axis` (Wald, "On fast construction of SAH-based bounding volume hierarchies",
// 2007): one pass bins the primitives; the children's bounds and centroid bounds are unions of
// bins, so no further pass is needed. Falls back to the median when no bin split divides them.
Split sahSplit(std::vector<Prim>& prims, const BuildTask& task, int axis) {
    const uint32_t end = task.first + task.count;
    const float lo = task.centroids.lo[axis];
    const float scale = float(kBins) * 0.999f / (task.centroids.hi[axis] - task.centroids.lo[axis]);
    auto binOf = [&](const Prim& p) { return std::min(kBins - 1, int((p.centroid[axis] - lo) * scale)); };
    Bin bins[kBins];
    for (uint32_t i = task.first; i < end; ++i) {
        const Prim& p = prims[i];
        Bin& bin = bins[binOf(p)];
        bin.box.grow(p.box);
        bin.centroids.grow(p.centroid);
        bin.count++;
    }
    const int bestSplit = cheapestBinSplit(bins);
    if (bestSplit < 0) return medianSplit(prims, task, axis, true);
    Split split;
    auto* begin = prims.data() + task.first;
    split.mid =
        uint32_t(std::partition(begin, begin + task.count, [&](const Prim& p) { return binOf(p) < bestSplit; }) - prims.data());
    for (int k = 0; k < kBins; ++k) {
        (k < bestSplit ? split.leftBounds : split.rightBounds).grow(bins[k].box);
        (k < bestSplit ? split.leftCentroids : split.rightCentroids).grow(bins[k].centroids);
    }
    return split;
}

// How an interior node divides, along the axis its centroids spread most: the median for small
// nodes and coincident centroids, binned SAH otherwise.
Split splitNode(std::vector<Prim>& prims, const BuildTask& task) {
    const glm::vec3 extent = task.centroids.hi - task.centroids.lo;
    const int axis = extent.x >= extent.y ? (extent.x >= extent.z ? 0 : 2) : (extent.y >= extent.z ? 1 : 2);
    if (task.count <= kSmallNode || !(extent[axis] > 0)) return medianSplit(prims, task, axis, extent[axis] > 0);
    return sahSplit(prims, task, axis);
}

} // namespace

Bvh buildBvh(const std::vector<RtTriangle>& triangles, int maxLeafSize) {
    Bvh bvh;
    const size_t n = triangles.size();
    Box rootBounds, rootCentroids;
    std::vector<Prim> prims = primitivesOf(triangles, rootBounds, rootCentroids);
    bvh.nodes.reserve(n > 0 ? 2 * ((n + size_t(maxLeafSize) - 1) / size_t(maxLeafSize)) + 1 : 1);
    bvh.nodes.push_back({});

    std::vector<BuildTask> stack{{0, 0, uint32_t(n), 1, rootBounds, rootCentroids}};
    while (!stack.empty()) {
        const BuildTask task = stack.back();
        stack.pop_back();
        bvh.maxDepth = std::max(bvh.maxDepth, task.depth);
        BvhNode& node = bvh.nodes[size_t(task.node)];
        node.boundsMin = task.count ? task.bounds.lo : glm::vec3(0);
        node.boundsMax = task.count ? task.bounds.hi : glm::vec3(0);
        node.leftOrFirst = int32_t(task.first);
        node.count = int32_t(task.count);
        if (task.count <= uint32_t(maxLeafSize) || task.depth >= kMaxDepth) continue;

        const Split split = splitNode(prims, task);
        const int left = int(bvh.nodes.size());
        bvh.nodes[size_t(task.node)].leftOrFirst = left;
        bvh.nodes[size_t(task.node)].count = 0;
        bvh.nodes.push_back({});
        bvh.nodes.push_back({});
        stack.push_back(
            {left + 1, split.mid, task.first + task.count - split.mid, task.depth + 1, split.rightBounds, split.rightCentroids});
        stack.push_back({left, task.first, split.mid - task.first, task.depth + 1, split.leftBounds, split.leftCentroids});
    }
    bvh.triangles.reserve(n); // appended, not resized: default-constructing 96 bytes a triangle first costs as much
    for (size_t i = 0; i < n; ++i) bvh.triangles.push_back(triangles[prims[i].index]);
    return bvh;
}

std::vector<RtTriangle> sceneTriangles(const scene::Scene& scene) {
    std::vector<RtTriangle> out;
    for (const auto& inst : scene.instances) {
        const glm::dmat4 world(inst.world);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        for (const auto& prim : scene.meshes[size_t(inst.mesh)].primitives) {
            for (size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
                RtTriangle t;
                glm::vec3* v[3] = {&t.v0, &t.v1, &t.v2};
                glm::vec4* nn[3] = {&t.n0, &t.n1, &t.n2};
                for (int k = 0; k < 3; ++k) {
                    const scene::Vertex& vx = prim.vertices[prim.indices[i + size_t(k)]];
                    *v[k] = glm::vec3(world * glm::dvec4(glm::dvec3(vx.position), 1.0));
                    glm::dvec3 n = normalMatrix * glm::dvec3(vx.normal);
                    const double len = glm::length(n);
                    *nn[k] = glm::vec4(len > 0 ? glm::vec3(n / len) : glm::vec3(0, 0, 1), 0.0f);
                }
                t.material = prim.material;
                t.node = inst.node;
                out.push_back(t);
            }
        }
    }
    return out;
}

bool intersectWatertight(const Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, Hit& hit) {
    const glm::vec3& dir = ray.direction;
    // The axis where the direction is largest becomes z; the winding is kept by swapping x and y.
    const glm::vec3 a = glm::abs(dir);
    int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (dir[kz] < 0.0f) std::swap(kx, ky);
    const float Sx = dir[kx] / dir[kz], Sy = dir[ky] / dir[kz], Sz = 1.0f / dir[kz];

    const glm::vec3 A = v0 - ray.origin, B = v1 - ray.origin, C = v2 - ray.origin;
    const float Ax = A[kx] - Sx * A[kz], Ay = A[ky] - Sy * A[kz];
    const float Bx = B[kx] - Sx * B[kz], By = B[ky] - Sy * B[kz];
    const float Cx = C[kx] - Sx * C[kz], Cy = C[ky] - Sy * C[kz];
    float U = Cx * By - Cy * Bx, V = Ax * Cy - Ay * Cx, W = Bx * Ay - By * Ax;
    if (U == 0.0f || V == 0.0f || W == 0.0f) { // exactly on an edge in float: decide in double (the paper's fallback)
        U = float(double(Cx) * double(By) - double(Cy) * double(Bx));
        V = float(double(Ax) * double(Cy) - double(Ay) * double(Cx));
        W = float(double(Bx) * double(Ay) - double(By) * double(Ax));
    }
    if ((U < 0.0f || V < 0.0f || W < 0.0f) && (U > 0.0f || V > 0.0f || W > 0.0f)) return false;
    const float det = U + V + W;
    if (det == 0.0f) return false;
    const float Az = Sz * A[kz], Bz = Sz * B[kz], Cz = Sz * C[kz];
    const float T = U * Az + V * Bz + W * Cz;
    const float t = T / det;
    if (!(t > ray.tMin && t < ray.tMax)) return false;
    hit.t = t;
    hit.u = U / det;
    hit.v = V / det;
    hit.w = W / det;
    return true;
}

namespace {

// Slab test; tFar is widened by 1 + 2 gamma(3) so the box test never rejects a ray the
// watertight triangle test would accept (Ize, "Robust BVH ray traversal", JCGT 2013).
bool hitBox(const BvhNode& node, const glm::vec3& origin, const glm::vec3& inv, float tMin, float tMax, float& tEntry) {
    const glm::vec3 t0 = (node.boundsMin - origin) * inv, t1 = (node.boundsMax - origin) * inv;
    const glm::vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
    const float tNear = std::max(std::max(lo.x, lo.y), std::max(lo.z, tMin));
    const float tFar = std::min(std::min(hi.x, hi.y), std::min(hi.z, tMax)) * 1.0000004f;
    tEntry = tNear;
    return tNear <= tFar;
}

} // namespace

Hit traceClosest(const Bvh& bvh, const Ray& ray, int skipNode) {
    Hit best;
    if (bvh.nodes.empty() || bvh.triangles.empty()) return best;
    Ray r = ray;
    // Zero (and denormal) components would give inf, and 0 * inf = NaN where the origin lies on
    // a box face; a huge finite inverse keeps the slab test conservative there.
    glm::vec3 inv;
    for (int a = 0; a < 3; ++a) inv[a] = std::fabs(r.direction[a]) > 1e-30f ? 1.0f / r.direction[a] : 1e30f;
    int stack[64];
    int top = 0;
    float entry;
    if (!hitBox(bvh.nodes[0], r.origin, inv, r.tMin, r.tMax, entry)) return best;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = bvh.nodes[size_t(stack[--top])];
        if (node.count > 0) {
            for (int i = node.leftOrFirst; i < node.leftOrFirst + node.count; ++i) {
                const RtTriangle& t = bvh.triangles[size_t(i)];
                if (t.node == skipNode && skipNode >= 0) continue;
                Hit h;
                if (intersectWatertight(r, t.v0, t.v1, t.v2, h)) {
                    h.triangle = i;
                    best = h;
                    r.tMax = h.t;
                }
            }
            continue;
        }
        float e0, e1;
        const bool h0 = hitBox(bvh.nodes[size_t(node.leftOrFirst)], r.origin, inv, r.tMin, r.tMax, e0);
        const bool h1 = hitBox(bvh.nodes[size_t(node.leftOrFirst + 1)], r.origin, inv, r.tMin, r.tMax, e1);
        if (h0 && h1) { // the nearer child is popped first
            const bool leftFirst = e0 <= e1;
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

} // namespace obscura::raytrace
