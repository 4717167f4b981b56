// Decoded data against the uncompressed files the tools were given (tests/data/compressed,
// tools/dev/make-compressed-corpus.sh): Draco vertices within the quantization step the encoder
// was told to use, WebP pixels equal to the PNG's, EXT_mesh_gpu_instancing transforms equal to
// the source's nodes; and a KTX2 texture with a PNG fallback drawn from the fallback.
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_access.hpp>
#include <gtest/gtest.h>

#include "scene/gltf_loader.h"
#include "support/expect_input_error.h"
#include "support/image_compare.h"
#include "util/error.h"

namespace obscura::test {
namespace {

scene::Scene load(const std::string& relative) { return scene::loadScene(sourcePath(relative)); }

double area(const scene::Primitive& p) {
    double sum = 0;
    for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
        const glm::dvec3 a = p.vertices[p.indices[i]].position, b = p.vertices[p.indices[i + 1]].position,
                         c = p.vertices[p.indices[i + 2]].position;
        sum += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return sum;
}

// gltf-transform draco's default quantization (14 bits position, 10 normal, 12 texcoord) over
// the box's extent 1 and UV range 1: a decoded value is within one step of the source's.
TEST(DecodedGeometry, DracoBoxMatchesItsSourceWithinTheQuantizationStep) {
    const scene::Scene source = load("tests/data/box.gltf");
    const scene::Scene decoded = load("tests/data/compressed/gt_draco_box.glb");
    ASSERT_EQ(decoded.meshes.size(), 1u);
    ASSERT_EQ(decoded.meshes[0].primitives.size(), 1u);
    const auto& s = source.meshes.at(0).primitives.at(0);
    const auto& d = decoded.meshes[0].primitives[0];
    EXPECT_EQ(d.indices.size(), s.indices.size()) << "triangles";
    EXPECT_EQ(d.vertices.size(), s.vertices.size());
    const double positionStep = 1.0 / ((1 << 14) - 1), normalStep = 2.0 / ((1 << 10) - 1), uvStep = 1.0 / ((1 << 12) - 1);
    for (size_t i = 0; i < d.vertices.size(); ++i) {
        // The source vertex it came from: Draco may reorder vertices, so the nearest one.
        double best = std::numeric_limits<double>::infinity();
        size_t match = 0;
        for (size_t k = 0; k < s.vertices.size(); ++k) {
            const double e = glm::length(glm::dvec3(d.vertices[i].position - s.vertices[k].position)) +
                             glm::length(glm::dvec3(d.vertices[i].normal - s.vertices[k].normal)) +
                             glm::length(glm::dvec2(d.vertices[i].uv0 - s.vertices[k].uv0));
            if (e < best) best = e, match = k;
        }
        const auto& sv = s.vertices[match];
        for (int c = 0; c < 3; ++c) {
            EXPECT_LE(std::fabs(d.vertices[i].position[c] - sv.position[c]), positionStep) << "vertex " << i;
            EXPECT_LE(std::fabs(d.vertices[i].normal[c] - sv.normal[c]), normalStep) << "vertex " << i;
        }
        for (int c = 0; c < 2; ++c) EXPECT_LE(std::fabs(d.vertices[i].uv0[c] - sv.uv0[c]), uvStep) << "vertex " << i;
    }
    // The decoded indices make the same surface: 6 unit faces.
    EXPECT_NEAR(area(d), area(s), 12 * 2 * positionStep);
    EXPECT_NEAR(area(s), 6.0, 1e-9);
}

// The WebP images of gt_webp_lossless.glb (libwebp) against the PNGs it was made from (stb).
TEST(DecodedGeometry, LosslessWebpTexturesDecodeToThePngPixels) {
    const scene::Scene png = load("tests/data/compressed/plain_source.glb");
    const scene::Scene webp = load("tests/data/compressed/gt_webp_lossless.glb");
    ASSERT_EQ(webp.textures.size(), png.textures.size());
    for (size_t t = 0; t < png.textures.size(); ++t) {
        const auto& a = png.images.at(size_t(png.textures[t].image));
        const auto& b = webp.images.at(size_t(webp.textures[t].image));
        ASSERT_EQ(a.width, b.width) << "textures[" << t << "]";
        ASSERT_EQ(a.height, b.height) << "textures[" << t << "]";
        EXPECT_GT(a.width * a.height, 1u);
        EXPECT_TRUE(a.rgba8 == b.rgba8) << "textures[" << t << "]: WebP pixels differ from the PNG's";
    }
}

// gltf-transform instance turned the twin's sphere and torus nodes into two instanced nodes:
// the instances' world matrices are the source nodes' (as sets: the order may differ).
TEST(DecodedGeometry, GpuInstancesReproduceTheSourceNodesTransforms) {
    const scene::Scene source = load("tests/data/compressed/instanced_source.glb");
    const scene::Scene instanced = load("tests/data/compressed/gt_instance.glb");
    ASSERT_EQ(instanced.instances.size(), source.instances.size());
    int batched = 0;
    for (const auto& inst : instanced.instances) {
        batched += inst.batch >= 0;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& s : source.instances) {
            if (instanced.meshes[inst.mesh].name != source.meshes[s.mesh].name) continue;
            double e = 0;
            for (int c = 0; c < 4; ++c) e = std::max(e, double(glm::length(inst.world[c] - s.world[c])));
            best = std::min(best, e);
        }
        EXPECT_LT(best, 1e-5) << "an instance of " << instanced.meshes[inst.mesh].name << " matches no source node";
        if (inst.batch >= 0) {
            const glm::mat4 product = inst.nodeWorld * inst.local;
            for (int c = 0; c < 4; ++c) EXPECT_LT(glm::length(product[c] - inst.world[c]), 1e-5) << "world == nodeWorld * local";
        }
    }
    EXPECT_EQ(batched, 6) << "three spheres and three tori";
}

// A KTX2 texture (KHR_texture_basisu, optional) with a PNG "source": the PNG is drawn, the
// KTX2 bytes are never decoded.
TEST(DecodedGeometry, OptionalBasisuTextureFallsBackToItsPng) {
    const std::string png = "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==";
    const std::string ktx2 = "q0tUWCAyMLsNChoK"; // the KTX2 magic, and nothing else
    const std::string text = R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_texture_basisu"],
      "images": [{"uri": "data:image/png;base64,)" +
                             png + R"("}, {"uri": "data:image/ktx2;base64,)" + ktx2 + R"("}],
      "textures": [{"source": 0, "extensions": {"KHR_texture_basisu": {"source": 1}}}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]})";
    const std::vector<unsigned char> bytes(text.begin(), text.end());
    const scene::Scene s = scene::loadSceneFromMemory(bytes, "basisu_fallback.gltf", sourcePath("tests/data"));
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].image, 0) << "the PNG";
    const auto& image = s.images.at(0);
    ASSERT_EQ(image.width * image.height, 1u);
    EXPECT_EQ(image.rgba8[3], 255);
}

// Required, the same texture is refused, naming the extension and why.
TEST(DecodedGeometry, RequiredBasisuIsRefusedByName) {
    const std::string text = R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_texture_basisu"],
      "extensionsRequired": ["KHR_texture_basisu"]})";
    const std::vector<unsigned char> bytes(text.begin(), text.end());
    expectInputError([&] { scene::loadSceneFromMemory(bytes, "basisu_required.gltf", sourcePath("tests/data")); },
                     {"\"KHR_texture_basisu\" is not supported", "Basis Universal"}, "loaded");
}

} // namespace
} // namespace obscura::test
