// obscura::scene::loadScene on the files of tests/data (written by
// tools/dev/scenegen/generate_test_data.py, which states the values asserted here): every
// component type, normalized integers, sparse accessors, strips and fans, interleaved views,
// missing attributes, .glb, node hierarchies, cameras, samplers, texture transforms.
#include <cmath>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "support/expect_input_error.h"
#include "support/image_compare.h"
#include "util/error.h"

namespace obscura::test {
namespace {

using scene::Scene;

Scene load(const std::string& name, const scene::LoadOptions& options = {}) {
    return scene::loadScene(sourcePath("tests/data/" + name), options);
}

constexpr float kEps = 1e-6f;

::testing::AssertionResult near(glm::vec4 a, glm::vec4 b, float eps = kEps) {
    for (int i = 0; i < 4; ++i)
        if (!(std::fabs(a[i] - b[i]) <= eps))
            return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs (" << b.x
                                                 << ", " << b.y << ", " << b.z << ", " << b.w << ")";
    return ::testing::AssertionSuccess();
}
::testing::AssertionResult near(glm::vec3 a, glm::vec3 b, float eps = kEps) {
    return near(glm::vec4(a, 0), glm::vec4(b, 0), eps);
}
::testing::AssertionResult near(glm::vec2 a, glm::vec2 b, float eps = kEps) {
    return near(glm::vec4(a, 0, 0), glm::vec4(b, 0, 0), eps);
}
::testing::AssertionResult near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c) {
        auto r = near(a[c], b[c], eps);
        if (!r) return r << " in column " << c;
    }
    return ::testing::AssertionSuccess();
}

glm::vec3 faceNormal(const scene::Primitive& p, size_t t) {
    const glm::vec3 a = p.vertices[p.indices[t]].position, b = p.vertices[p.indices[t + 1]].position,
                    c = p.vertices[p.indices[t + 2]].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

// The positions of the triangle list, in index order (flat normals unshare vertices, so this is
// what survives of the index buffer).
std::vector<glm::vec3> trianglePositions(const scene::Primitive& p) {
    std::vector<glm::vec3> out;
    for (uint32_t i : p.indices) out.push_back(p.vertices[i].position);
    return out;
}

TEST(Loader, BoxHasTwentyFourVerticesAndTheRootMatrixTurnsZUpIntoYUp) {
    const Scene s = load("box.gltf");
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.meshes[0].primitives.size(), 1u);
    const auto& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.vertices.size(), 24u);
    ASSERT_EQ(p.indices.size(), 36u);
    // +X face first: its top-left vertex, normal, and the first triangle (CCW from outside)
    EXPECT_TRUE(near(p.vertices[0].position, {0.5f, 0.5f, 0.5f}));
    EXPECT_TRUE(near(p.vertices[0].normal, {1, 0, 0}));
    EXPECT_EQ(p.indices[0], 0u);
    EXPECT_EQ(p.indices[1], 2u);
    EXPECT_EQ(p.indices[2], 1u);
    for (size_t t = 0; t < p.indices.size(); t += 3)
        EXPECT_GT(glm::dot(faceNormal(p, t), p.vertices[p.indices[t]].normal), 0.99f) << "triangle " << t / 3 << " winds inwards";
    EXPECT_TRUE(near(p.boundsMin, glm::vec3(-0.5f)));
    EXPECT_TRUE(near(p.boundsMax, glm::vec3(0.5f)));
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_EQ(s.instances[0].node, 0); // the mesh node, child of the root
    // The root's matrix (column-major 1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1): y -> -z, z -> y.
    EXPECT_TRUE(near(glm::vec3(s.instances[0].world * glm::vec4(0, 1, 0, 0)), {0, 0, -1}));
    EXPECT_TRUE(near(glm::vec3(s.instances[0].world * glm::vec4(0, 0, 1, 0)), {0, 1, 0}));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_TRUE(near(s.materials[0].baseColorFactor, {0.8f, 0, 0, 1}));
    EXPECT_FLOAT_EQ(s.materials[0].roughness, 0.5f);
    EXPECT_EQ(p.material, 0);
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].type, scene::Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.6f);
    EXPECT_FLOAT_EQ(s.cameras[0].znear, 0.1f);
    EXPECT_FLOAT_EQ(s.cameras[0].zfar, 50.0f);
    EXPECT_TRUE(near(glm::vec3(s.cameras[0].world[3]), {0, 0, 3}));
}

void expectSameGeometry(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t m = 0; m < a.meshes.size(); ++m) {
        ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
        for (size_t i = 0; i < a.meshes[m].primitives.size(); ++i) {
            const auto &pa = a.meshes[m].primitives[i], &pb = b.meshes[m].primitives[i];
            EXPECT_EQ(pa.indices, pb.indices);
            ASSERT_EQ(pa.vertices.size(), pb.vertices.size());
            for (size_t v = 0; v < pa.vertices.size(); ++v) {
                EXPECT_TRUE(near(pa.vertices[v].position, pb.vertices[v].position)) << "vertex " << v;
                EXPECT_TRUE(near(pa.vertices[v].normal, pb.vertices[v].normal)) << "vertex " << v;
            }
        }
    }
    ASSERT_EQ(a.instances.size(), b.instances.size());
    for (size_t i = 0; i < a.instances.size(); ++i) EXPECT_TRUE(near(a.instances[i].world, b.instances[i].world));
}

TEST(Loader, GlbAndExternalBinLoadTheSameBoxAsEmbeddedGltf) {
    const Scene gltf = load("box.gltf");
    expectSameGeometry(gltf, load("box.glb"));
    expectSameGeometry(gltf, load("box_external.gltf"));
}

TEST(Loader, LoadFromMemoryEqualsLoadFromFile) {
    const std::string path = sourcePath("tests/data/box.glb");
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expectSameGeometry(load("box.glb"), scene::loadSceneFromMemory(bytes, "box.glb", sourcePath("tests/data")));
}

TEST(Loader, InterleavedPositionsAndNormalsMatchTheSeparateBox) {
    const Scene interleaved = load("box_interleaved.gltf");
    const Scene separate = load("box.gltf");
    const auto &a = interleaved.meshes[0].primitives[0], &b = separate.meshes[0].primitives[0];
    ASSERT_EQ(a.vertices.size(), 24u);
    for (size_t v = 0; v < 24; ++v) {
        EXPECT_TRUE(near(a.vertices[v].position, b.vertices[v].position)) << v;
        EXPECT_TRUE(near(a.vertices[v].normal, b.vertices[v].normal)) << v;
    }
    EXPECT_EQ(a.indices, b.indices);
}

TEST(Loader, FloatVertexColorsOnePerFace) {
    const Scene s = load("box_vertex_colors.gltf");
    const auto& p = s.meshes[0].primitives[0];
    ASSERT_TRUE(p.hasVertexColors);
    const glm::vec3 faces[6] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
    for (size_t v = 0; v < 24; ++v) EXPECT_TRUE(near(p.vertices[v].color, glm::vec4(faces[v / 4], 1))) << v;
    EXPECT_TRUE(s.materials[0].unlit);
}

TEST(Loader, NormalizedUbyteAndUshortVertexColorsVec3AndVec4) {
    const Scene s = load("vertex_color_formats.gltf");
    const auto& prims = s.meshes[0].primitives;
    ASSERT_EQ(prims.size(), 5u);
    // flat normals keep the vertex order of a 3-vertex non-indexed triangle
    const float third = 51.0f / 255.0f, third16 = 13107.0f / 65535.0f;
    EXPECT_TRUE(near(prims[0].vertices[0].color, {1, 0, 0, 1})); // UNSIGNED_BYTE VEC3: alpha 1
    EXPECT_TRUE(near(prims[0].vertices[2].color, {0, 0, third, 1}));
    EXPECT_TRUE(near(prims[1].vertices[1].color, {0, 1, 0, 128.0f / 255.0f})); // UNSIGNED_BYTE VEC4
    EXPECT_TRUE(near(prims[1].vertices[2].color, {0, 0, third, 0}));
    EXPECT_TRUE(near(prims[2].vertices[1].color, {0, 1, 0, 1})); // UNSIGNED_SHORT VEC3
    EXPECT_TRUE(near(prims[2].vertices[2].color, {0, 0, third16, 1}));
    EXPECT_TRUE(near(prims[3].vertices[1].color, {0, 1, 0, 32768.0f / 65535.0f})); // UNSIGNED_SHORT VEC4
    EXPECT_TRUE(near(prims[4].vertices[2].color, {0, 0, 0.2f, 1}));                // FLOAT VEC3
    for (const auto& p : prims) EXPECT_TRUE(p.hasVertexColors);
}

TEST(Loader, EveryPositionComponentTypeNormalizedAndNot) {
    const Scene s = load("component_types.gltf");
    const auto& prims = s.meshes[0].primitives;
    ASSERT_EQ(prims.size(), 14u);
    auto pos = [&](int prim, int vertex) { return prims[prim].vertices[vertex].position; };
    // BYTE normalized: c / 127, and -128 clamps to -1 (glTF 2.0, 3.11)
    EXPECT_TRUE(near(pos(0, 0), {-1, 0, 1}));
    EXPECT_TRUE(near(pos(0, 1), {-1, 64.0f / 127.0f, 1.0f / 127.0f}));
    // UNSIGNED_BYTE normalized: c / 255
    EXPECT_TRUE(near(pos(1, 0), {1, 0, 128.0f / 255.0f}));
    EXPECT_TRUE(near(pos(1, 1), {0.2f, 0.4f, 0}));
    // SHORT normalized: c / 32767, -32768 clamps to -1
    EXPECT_TRUE(near(pos(2, 0), {-1, 0, 1}));
    EXPECT_TRUE(near(pos(2, 1), {-1, 16384.0f / 32767.0f, 1.0f / 32767.0f}));
    // UNSIGNED_SHORT normalized: c / 65535
    EXPECT_TRUE(near(pos(3, 0), {1, 0, 32768.0f / 65535.0f}));
    EXPECT_TRUE(near(pos(3, 1), {0.2f, 0, 0}));
    // not normalized: the integer values
    EXPECT_TRUE(near(pos(4, 0), {-5, 0, 7}));
    EXPECT_TRUE(near(pos(4, 1), {100, -100, 1}));
    EXPECT_TRUE(near(pos(5, 0), {200, 0, 3}));
    EXPECT_TRUE(near(pos(5, 1), {1, 2, 0}));
    EXPECT_TRUE(near(pos(6, 0), {-1000, 0, 1000}));
    EXPECT_TRUE(near(pos(6, 1), {300, -300, 0}));
    EXPECT_TRUE(near(pos(7, 0), {60000, 0, 2}));
    EXPECT_TRUE(near(pos(7, 1), {1, 0, 0}));
}

TEST(Loader, UbyteUshortAndUintIndicesGiveTheSameTriangles) {
    const Scene s = load("component_types.gltf");
    const glm::vec3 quad[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int prim : {8, 9, 10}) {
        const auto positions = trianglePositions(s.meshes[0].primitives[prim]);
        ASSERT_EQ(positions.size(), 6u) << "primitive " << prim;
        for (int k = 0; k < 6; ++k) EXPECT_TRUE(near(positions[k], quad[order[k]])) << "primitive " << prim << " index " << k;
    }
}

TEST(Loader, NormalizedUbyteAndUshortTexcoords) {
    const Scene s = load("component_types.gltf");
    for (int prim : {11, 12, 13}) {
        const auto& p = s.meshes[0].primitives[prim];
        ASSERT_TRUE(p.hasTexcoords);
        ASSERT_EQ(p.vertices.size(), 3u); // 4 vertices, TRIANGLES: the incomplete last triangle is dropped
        EXPECT_TRUE(near(p.vertices[0].uv0, {0, 1})) << prim;
        EXPECT_TRUE(near(p.vertices[1].uv0, {1, 0})) << prim;
        EXPECT_TRUE(near(p.vertices[2].uv0, {0.2f, 0.4f})) << prim;
    }
}

TEST(Loader, SparseAccessorReplacesOnlyTheListedVertices) {
    const Scene s = load("simple_sparse_accessor.gltf");
    ASSERT_EQ(s.meshes[0].primitives.size(), 2u);
    std::vector<glm::vec3> expected;
    for (int i = 0; i < 14; ++i) expected.push_back({float(i % 7), float(i / 7), 0});
    expected[8].y = expected[10].y = expected[12].y = 2;
    std::vector<int> idx;
    for (int i = 0; i < 6; ++i) idx.insert(idx.end(), {i, i + 1, i + 7, i + 7, i + 1, i + 8});
    const auto positions = trianglePositions(s.meshes[0].primitives[0]);
    ASSERT_EQ(positions.size(), idx.size());
    for (size_t k = 0; k < idx.size(); ++k) EXPECT_TRUE(near(positions[k], expected[idx[k]])) << "index " << k;
    EXPECT_FLOAT_EQ(s.meshes[0].primitives[0].boundsMax.y, 2.0f);
}

TEST(Loader, SparseAccessorWithoutBufferViewStartsFromZeros) {
    const Scene s = load("simple_sparse_accessor.gltf");
    const auto& p = s.meshes[0].primitives[1];
    ASSERT_EQ(p.vertices.size(), 3u);
    EXPECT_TRUE(near(p.vertices[0].position, {0, 0, 0}));
    EXPECT_TRUE(near(p.vertices[1].position, {1, 0, 0})); // values read from byteOffset 12
    EXPECT_TRUE(near(p.vertices[2].position, {0, 1, 0}));
}

TEST(Loader, StripsAndFansBecomeListsThatKeepTheWinding) {
    const Scene s = load("strips_and_fans.gltf");
    const auto& prims = s.meshes[0].primitives;
    ASSERT_EQ(prims.size(), 4u) << "the LINES primitive is skipped";
    const glm::vec3 strip[5] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
    const glm::vec3 fan[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
    // strip: (0 1 2) (2 1 3) (2 3 4), every odd triangle's first two swapped; fan: (0 1 2) (0 2 3) (0 3 4)
    const int stripOrder[9] = {0, 1, 2, 2, 1, 3, 2, 3, 4};
    const int fanOrder[9] = {0, 1, 2, 0, 2, 3, 0, 3, 4};
    for (int prim = 0; prim < 4; ++prim) {
        const auto positions = trianglePositions(prims[prim]);
        ASSERT_EQ(positions.size(), 9u) << prim;
        for (int k = 0; k < 9; ++k) {
            const glm::vec3 expected = prim < 2 ? strip[stripOrder[k]] : fan[fanOrder[k]];
            EXPECT_TRUE(near(positions[k], expected)) << "primitive " << prim << " index " << k;
        }
        for (size_t t = 0; t < 9; t += 3)
            EXPECT_TRUE(near(faceNormal(prims[prim], t), {0, 0, 1})) << "primitive " << prim << " triangle " << t / 3;
    }
}

TEST(Loader, MissingNormalGivesFlatNormals) {
    const Scene s = load("missing_attributes.gltf");
    const auto& p = s.meshes[0].primitives[0];
    ASSERT_EQ(p.vertices.size(), 6u); // unshared: one vertex per index
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(near(p.vertices[k].normal, {0, 0, 1})) << k;
    for (int k = 3; k < 6; ++k) EXPECT_TRUE(near(p.vertices[k].normal, {-1, 0, 0})) << k;
}

TEST(Loader, MissingTexcoordGivesZeros) {
    const Scene s = load("missing_attributes.gltf");
    const auto& p = s.meshes[0].primitives[1];
    EXPECT_FALSE(p.hasTexcoords);
    ASSERT_EQ(p.vertices.size(), 4u); // NORMAL given: vertices stay shared
    for (const auto& v : p.vertices) EXPECT_TRUE(near(v.uv0, {0, 0}));
    for (const auto& v : p.vertices) EXPECT_TRUE(near(v.normal, {0, 0, 1}));
}

TEST(Loader, ZeroLengthNormalsTakeTheAdjacentFaceNormals) {
    const Scene s = load("missing_attributes.gltf");
    const auto& p = s.meshes[0].primitives[2];
    ASSERT_EQ(p.vertices.size(), 4u);
    EXPECT_TRUE(near(p.vertices[0].normal, {0, 0, 1}));
    EXPECT_TRUE(near(p.vertices[1].normal, {0, 0, 1}));
    const float r = std::sqrt(0.5f);
    EXPECT_TRUE(near(p.vertices[2].normal, {-r, 0, r}, 1e-5f)) << "shared by both faces: the sum of their normals";
    EXPECT_TRUE(near(p.vertices[3].normal, {-1, 0, 0}));
}

TEST(Loader, NodeHierarchyComposesTrsAndMatrixParentFirst) {
    const Scene s = load("hierarchy.gltf");
    const glm::mat4 rootA = glm::translate(glm::mat4(1), {1, 2, 3});
    const glm::mat4 child = rootA * glm::translate(glm::mat4(1), {0, 1, 0}) *
                            glm::mat4_cast(glm::angleAxis(float(M_PI / 2), glm::vec3(0, 0, 1))) *
                            glm::scale(glm::mat4(1), {1, 2, 1});
    glm::mat4 grandLocal(2.0f);
    grandLocal[3] = {0, 0, 1, 1};
    const glm::mat4 grandchild = child * grandLocal;
    ASSERT_EQ(s.instances.size(), 3u);
    EXPECT_EQ(s.instances[0].node, 3);
    EXPECT_EQ(s.instances[1].node, 2);
    EXPECT_EQ(s.instances[2].node, 0);
    EXPECT_TRUE(near(s.instances[0].world, rootA));
    EXPECT_TRUE(near(s.instances[1].world, child));
    EXPECT_TRUE(near(s.instances[2].world, grandchild));
    // The grandchild's origin: child space (0,0,1) -> scaled (0,0,1) -> turned (0,0,1) -> + (0,1,0) + (1,2,3)
    EXPECT_TRUE(near(glm::vec3(grandchild * glm::vec4(0, 0, 0, 1)), {1, 3, 4}, 1e-5f));
    // and its x axis, scaled by 2, turned a quarter about z: (0, 2, 0)
    EXPECT_TRUE(near(glm::vec3(grandchild * glm::vec4(1, 0, 0, 0)), {0, 2, 0}, 1e-5f));
}

TEST(Loader, TheCameraIsTheLowestIndexNodeWithOneWhateverTheTraversalOrder) {
    const Scene s = load("hierarchy.gltf");
    ASSERT_EQ(s.cameras.size(), 2u);
    // nodes[1] (orthographic) comes after nodes[4] in the traversal, but has the lower index
    const auto& ortho = s.cameras[0];
    EXPECT_EQ(ortho.type, scene::Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(ortho.xmag, 3.0f);
    EXPECT_FLOAT_EQ(ortho.ymag, 2.0f);
    EXPECT_FLOAT_EQ(ortho.znear, 0.5f);
    EXPECT_FLOAT_EQ(ortho.zfar, 20.0f);
    // root B turns half a turn about y: (0,0,10) -> (0,0,-10), looking down +z
    EXPECT_TRUE(near(glm::vec3(ortho.world[3]), {0, 0, -10}, 1e-5f));
    EXPECT_TRUE(near(glm::vec3(ortho.world * glm::vec4(0, 0, -1, 0)), {0, 0, 1}, 1e-5f));
    const auto& persp = s.cameras[1];
    EXPECT_EQ(persp.type, scene::Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(persp.yfov, 0.5f);
    EXPECT_FLOAT_EQ(persp.zfar, 0.0f) << "no zfar: infinite";
    EXPECT_FLOAT_EQ(persp.aspectRatio, 0.0f) << "no aspectRatio: the output image's";
    EXPECT_TRUE(near(glm::vec3(persp.world[3]), {0, 0, -5}, 1e-5f));
}

TEST(Loader, PerspectiveAndOrthographicCameraParameters) {
    const Scene s = load("cameras.gltf");
    ASSERT_EQ(s.cameras.size(), 2u);
    EXPECT_EQ(s.cameras[0].type, scene::Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(s.cameras[0].aspectRatio, 1.5f);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.660593f);
    EXPECT_FLOAT_EQ(s.cameras[0].znear, 0.01f);
    EXPECT_FLOAT_EQ(s.cameras[0].zfar, 100.0f);
    EXPECT_TRUE(near(glm::vec3(s.cameras[0].world[3]), {0.5f, 0.5f, 3.0f}));
    EXPECT_EQ(s.cameras[1].type, scene::Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(s.cameras[1].xmag, 1.0f);
    EXPECT_FLOAT_EQ(s.cameras[1].ymag, 1.0f);
    EXPECT_FLOAT_EQ(s.cameras[1].zfar, 100.0f);
}

TEST(Loader, SamplersKeepTheirGlCodesAndDefaults) {
    const Scene s = load("texture_settings.gltf");
    ASSERT_EQ(s.samplers.size(), 4u);
    auto expectSampler = [&](int i, int mag, int min, int wrapS, int wrapT) {
        EXPECT_EQ(s.samplers[i].magFilter, mag) << i;
        EXPECT_EQ(s.samplers[i].minFilter, min) << i;
        EXPECT_EQ(s.samplers[i].wrapS, wrapS) << i;
        EXPECT_EQ(s.samplers[i].wrapT, wrapT) << i;
    };
    expectSampler(0, 9728, 9728, 10497, 10497);
    expectSampler(1, 9729, 9987, 33071, 33648);
    expectSampler(2, 9729, 9984, 33648, 33071);
    expectSampler(3, -1, -1, 10497, 10497); // nothing given: unspecified filters, REPEAT
    ASSERT_EQ(s.textures.size(), 5u);
    EXPECT_EQ(s.textures[1].sampler, 1);
    EXPECT_EQ(s.textures[4].sampler, -1);
    EXPECT_EQ(s.textures[4].image, 0);
}

TEST(Loader, ImagesDecodeRowZeroFirst) {
    const Scene s = load("texture_settings.gltf");
    ASSERT_EQ(s.images.size(), 1u);
    const auto& img = s.images[0];
    ASSERT_EQ(img.width, 8u);
    ASSERT_EQ(img.height, 8u);
    auto px = [&](int x, int y) {
        const uint8_t* p = &img.rgba8[(size_t(y) * 8 + x) * 4];
        return glm::vec4(p[0], p[1], p[2], p[3]);
    };
    EXPECT_TRUE(near(px(0, 0), {255, 0, 0, 255})) << "top-left red";
    EXPECT_TRUE(near(px(7, 0), {0, 255, 0, 255})) << "top-right green";
    EXPECT_TRUE(near(px(0, 7), {0, 0, 255, 255})) << "bottom-left blue";
    EXPECT_TRUE(near(px(7, 7), {255, 255, 0, 255})) << "bottom-right yellow";
}

TEST(Loader, TextureTransformMatchesTheExtensionsExamples) {
    const Scene s = load("texture_settings.gltf");
    auto uv = [&](int material, glm::vec2 in) {
        return glm::vec2(s.materials[material].baseColorTexture.uvTransform * glm::vec3(in, 1));
    };
    // material 0: no transform
    EXPECT_TRUE(near(uv(0, {0.3f, 0.7f}), {0.3f, 0.7f}));
    // "offset [0, 1], rotation pi/2, scale [0.5, 0.5]: the lower left quadrant, rotated clockwise 90 degrees"
    EXPECT_TRUE(near(uv(1, {0, 0}), {0, 1}, 1e-5f));
    EXPECT_TRUE(near(uv(1, {1, 0}), {0, 0.5f}, 1e-5f));
    EXPECT_TRUE(near(uv(1, {0, 1}), {0.5f, 1}, 1e-5f));
    EXPECT_TRUE(near(uv(1, {1, 1}), {0.5f, 0.5f}, 1e-5f));
    // "offset [0, 1], scale [1, -1]: inverts the T axis"
    EXPECT_TRUE(near(uv(2, {0.25f, 0.0f}), {0.25f, 1.0f}));
    EXPECT_TRUE(near(uv(2, {0.25f, 0.75f}), {0.25f, 0.25f}));
}

TEST(Loader, UnlitAlphaModesCutoffAndDoubleSided) {
    const Scene s = load("texture_settings.gltf");
    ASSERT_EQ(s.materials.size(), 10u);
    EXPECT_FALSE(s.materials[0].unlit);
    EXPECT_TRUE(s.materials[5].unlit);
    EXPECT_TRUE(near(s.materials[5].baseColorFactor, {0.2f, 0.4f, 0.6f, 1}));
    EXPECT_EQ(s.materials[6].alphaMode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(s.materials[6].alphaCutoff, 0.3f);
    EXPECT_EQ(s.materials[7].alphaMode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(s.materials[7].alphaCutoff, 0.5f) << "glTF's default cutoff";
    EXPECT_EQ(s.materials[8].alphaMode, scene::AlphaMode::Blend);
    EXPECT_TRUE(s.materials[8].doubleSided);
    EXPECT_EQ(s.materials[9].alphaMode, scene::AlphaMode::Opaque);
    EXPECT_FALSE(s.materials[9].doubleSided);
    // The plan gives masked and blended materials their own pipelines.
    const RenderPlan plan = buildRenderPlan(s, {});
    EXPECT_NE(plan.pipelineOf(6), plan.pipelineOf(9));
    EXPECT_NE(plan.pipelineOf(8), plan.pipelineOf(9));
}

TEST(Loader, BoxTexturedReferencesItsImageThroughTextureAndSampler) {
    const Scene s = load("box_textured.gltf");
    const auto& m = s.materials[0];
    ASSERT_TRUE(bool(m.baseColorTexture));
    const auto& t = s.textures[m.baseColorTexture.texture];
    EXPECT_EQ(s.images[t.image].width, 8u);
    EXPECT_EQ(s.samplers[t.sampler].magFilter, 9728);
    EXPECT_EQ(s.samplers[t.sampler].wrapS, 33071);
    EXPECT_TRUE(s.meshes[0].primitives[0].hasTexcoords);
    EXPECT_TRUE(near(s.meshes[0].primitives[0].vertices[16].uv0, {0, 0})) << "+Z face, top-left vertex";
}

TEST(Loader, MemoryBudgetRefusesALargeDecodeBeforeAllocating) {
    scene::LoadOptions options;
    options.memoryBudget = 1024; // bytes: the box needs 24 x 64 for its vertices alone
    expectInputError([&] { load("box.gltf", options); }, {"memory budget"}, "expected an InputError");
}

} // namespace
} // namespace obscura::test
