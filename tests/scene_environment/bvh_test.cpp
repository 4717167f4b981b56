// The CPU BVH and watertight ray-triangle test (engine/raytrace/bvh.h): the hierarchy against
// brute force on random rays and triangles, watertightness on shared edges and vertices, and
// the build time of a 1M-triangle mesh (printed, not asserted).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <time.h>

#include <gtest/gtest.h>

#include "raytrace/bvh.h"
#include "raytrace_test_data.h"

namespace obscura::test {
namespace {

using raytrace::Hit;
using raytrace::Ray;

Hit bruteForce(const raytrace::Bvh& bvh, Ray ray) {
    Hit best;
    for (size_t i = 0; i < bvh.triangles.size(); ++i) {
        Hit h;
        const auto& t = bvh.triangles[i];
        if (raytrace::intersectWatertight(ray, t.v0, t.v1, t.v2, h)) {
            h.triangle = int(i);
            best = h;
            ray.tMax = h.t;
        }
    }
    return best;
}

TEST(Bvh, ClosestHitMatchesBruteForceOnRandomRaysAndTriangles) {
    const raytrace::Bvh bvh = raytrace::buildBvh(randomTriangles(3000, 7));
    ASSERT_EQ(bvh.triangles.size(), 3000u);
    const auto rays = randomRays(4000, 11);
    int hits = 0;
    for (const Ray& r : rays) {
        const Hit a = raytrace::traceClosest(bvh, r), b = bruteForce(bvh, r);
        ASSERT_EQ(bool(a), bool(b)) << "ray from (" << r.origin.x << "," << r.origin.y << "," << r.origin.z << ")";
        if (!a) continue;
        hits++;
        EXPECT_EQ(a.t, b.t); // the same test on the same triangle: bit-identical
    }
    EXPECT_GT(hits, 1000); // the rays do hit things
}

TEST(Bvh, EveryTriangleIsInExactlyOneLeaf) {
    const raytrace::Bvh bvh = raytrace::buildBvh(randomTriangles(5000, 3), 4);
    std::vector<int> seen(bvh.triangles.size(), 0);
    for (const auto& n : bvh.nodes)
        for (int i = n.leftOrFirst; n.count > 0 && i < n.leftOrFirst + n.count; ++i) seen[size_t(i)]++;
    for (int s : seen) ASSERT_EQ(s, 1);
    EXPECT_LE(bvh.maxDepth, 48);
}

TEST(Watertight, RaysThroughTheSharedEdgesAndVertexOfAFanAllHit) {
    const raytrace::Bvh bvh = raytrace::buildBvh(fanTriangles());
    for (const Ray& r : fanRays()) {
        ASSERT_TRUE(raytrace::traceClosest(bvh, r))
            << "ray through (" << r.origin.x + r.direction.x << "," << r.origin.y + r.direction.y << ") slipped through";
    }
}

TEST(Watertight, RaysThroughEveryEdgeOfATiltedGridHit) {
    const raytrace::Bvh bvh = raytrace::buildBvh(gridTriangles());
    int misses = 0;
    const auto rays = gridEdgeRays();
    for (const Ray& r : rays) misses += raytrace::traceClosest(bvh, r) ? 0 : 1;
    EXPECT_EQ(misses, 0) << "of " << rays.size() << " rays through shared edges and vertices";
}

TEST(Watertight, RaysExactlyAlongAnEdgeInTheTrianglesPlaneDoNotCount) {
    // A ray in the plane of the triangle has no crossing point: the determinant is 0.
    Hit h;
    Ray r;
    r.origin = {-1, 0, 0};
    r.direction = {1, 0, 0};
    EXPECT_FALSE(raytrace::intersectWatertight(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, h));
}

TEST(BvhBench, BuildsAMillionTriangleMesh) {
    const auto triangles = heightfieldTriangles(708); // 2 * 707^2 = 999,698 triangles
    // Thread CPU time as well as wall time: on a shared machine the wall time counts the others' work.
    timespec cpu0{}, cpu1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
    const auto start = std::chrono::steady_clock::now();
    const raytrace::Bvh bvh = raytrace::buildBvh(triangles);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
    const double cpuMs = double(cpu1.tv_sec - cpu0.tv_sec) * 1e3 + double(cpu1.tv_nsec - cpu0.tv_nsec) * 1e-6;
    std::printf("[bench] BVH build (binned SAH, 16 bins, leaves <= 4, one thread): %zu triangles in %.1f ms CPU "
                "(%.1f ms wall), %zu nodes, depth %d\n",
                bvh.triangles.size(), cpuMs, ms, bvh.nodes.size(), bvh.maxDepth);
    RecordProperty("bvh_build_ms", std::to_string(ms));
    // A few rays against brute force on the big mesh too.
    const auto rays = randomRays(8, 5);
    for (const Ray& r : rays) {
        const Hit a = raytrace::traceClosest(bvh, r), b = bruteForce(bvh, r);
        ASSERT_EQ(bool(a), bool(b));
        if (a) {
            EXPECT_EQ(a.t, b.t);
        }
    }
}

} // namespace
} // namespace obscura::test
