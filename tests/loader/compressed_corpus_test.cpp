// tests/data/compressed: files written by glTF Transform and gltfpack (tools/dev/make-compressed-corpus.sh)
// from our own uncompressed scenes, each rendered against its source. Lossless encodings
// (WebP lossless, weld + dedup) must give identical pixels; instancing, whose transforms are
// multiplied on the GPU where the source's nodes have them pre-multiplied, may differ by the
// rounding of that product: at most 1/255 in at most 0.01 % of the channel values; lossy encodings
// (Draco and meshopt with their vertex quantization, lossy WebP) at least 35 dB PSNR over RGBA.
// The reference is the tools' input as the loader reads it uncompressed, not our decoder.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/image_compare.h"
#include "support/run_command.h"
#include "support/test_gpu.h"

namespace obscura::test {
namespace {
using nlohmann::json;

const std::string kFolder = "tests/data/compressed/";
constexpr double kLossyMinPsnr = 35.0;

struct CorpusCase {
    std::string file, source;
    std::string kind; // identical, rounding or lossy
    std::vector<std::string> used, required, modes, filters;
};

std::vector<CorpusCase> corpus() {
    std::vector<CorpusCase> out;
    std::ifstream in(sourcePath(kFolder + "corpus.json"));
    if (!in) return out;
    for (const json& c : json::parse(in)) {
        CorpusCase k;
        k.file = c.at("file");
        k.source = c.at("source");
        k.kind = c.at("kind");
        k.used = c.at("extensionsUsed").get<std::vector<std::string>>();
        k.required = c.at("extensionsRequired").get<std::vector<std::string>>();
        k.modes = c.at("meshoptModes").get<std::vector<std::string>>();
        k.filters = c.at("meshoptFilters").get<std::vector<std::string>>();
        out.push_back(k);
    }
    return out;
}

// The JSON of a .gltf or .glb, read here (not by the loader).
json documentOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 20 && std::string(bytes.data(), 4) == "glTF") {
        uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        return json::parse(std::string(bytes.data() + 20, length));
    }
    return json::parse(std::string(bytes.begin(), bytes.end()));
}

int batchesOf(const scene::Scene& s) {
    std::set<int> batches;
    for (const auto& i : s.instances)
        if (i.batch >= 0) batches.insert(i.batch);
    return int(batches.size());
}

class CompressedCorpus : public GpuTest, public ::testing::WithParamInterface<CorpusCase> {};

TEST_P(CompressedCorpus, RendersLikeItsUncompressedSource) {
    const CorpusCase& c = GetParam();
    // The committed file still uses what the manifest says (a regenerated corpus that lost its
    // compression would otherwise pass as a copy of the source).
    const json doc = documentOf(sourcePath(kFolder + c.file));
    std::vector<std::string> used = doc.value("extensionsUsed", std::vector<std::string>());
    std::sort(used.begin(), used.end());
    ASSERT_EQ(used, c.used) << c.file << ": extensionsUsed differs from corpus.json";

    RenderSettings settings;
    settings.width = 320;
    settings.height = 240;
    const Rendered source = render(kFolder + c.source, settings);
    const Rendered variant = render(kFolder + c.file, settings);
    ASSERT_GT(nonBackgroundShare(source.image), 0.05) << "the source renders (almost) blank";
    const bool instanced = std::count(c.used.begin(), c.used.end(), "EXT_mesh_gpu_instancing") > 0;
    if (instanced) {
        EXPECT_GT(batchesOf(variant.scene), 0) << "EXT_mesh_gpu_instancing gives instanced batches";
        EXPECT_EQ(variant.scene.instances.size(), source.scene.instances.size()) << "one mesh instance per source node";
    }

    const CompareResult r = compareImages(variant.image, source.image);
    ASSERT_TRUE(r.sizeMatches);
    if (c.kind == "identical") {
        EXPECT_EQ(r.maxError, 0) << c.file << " is a lossless encoding of " << c.source << ": " << r.describe();
    } else if (c.kind == "rounding") {
        EXPECT_LE(r.maxError, 1) << c.file << " against " << c.source << ": " << r.describe();
        // With differences of at most 1, the mean is the share of channel values that differ.
        EXPECT_LE(r.meanError, 1e-4) << "at most 0.01 % of the channel values differ: " << r.describe();
    } else {
        ASSERT_EQ(c.kind, "lossy") << "corpus.json: unknown kind";
        EXPECT_GE(r.psnr, kLossyMinPsnr) << c.file << " against " << c.source << ": " << r.describe();
    }
    if (::testing::Test::HasFailure()) {
        writePng(outputDir() + "/compressed_" + c.file + ".png", variant.image);
        writePng(outputDir() + "/compressed_" + c.file + "_source.png", source.image);
        writePng(outputDir() + "/compressed_" + c.file + "_diff.png", diffImage(variant.image, source.image));
    }
    std::cout << c.file << ": " << r.describe() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Compressed, CompressedCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) {
                             std::string name = info.param.file;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

// What the corpus must cover, so that regenerating it cannot quietly drop a decoder path.
TEST(CompressedCorpusCoverage, EveryEncodingModeAndFilterIsPresent) {
    const auto cases = corpus();
    ASSERT_GE(cases.size(), 10u) << "tests/data/compressed/corpus.json missing or short: run tools/dev/make-compressed-corpus.sh";
    std::set<std::string> used, required, modes, filters;
    int identical = 0;
    for (const auto& c : cases) {
        used.insert(c.used.begin(), c.used.end());
        required.insert(c.required.begin(), c.required.end());
        modes.insert(c.modes.begin(), c.modes.end());
        filters.insert(c.filters.begin(), c.filters.end());
        identical += c.kind == "identical";
    }
    for (const char* e : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_texture_webp", "EXT_mesh_gpu_instancing",
                          "KHR_mesh_quantization"})
        EXPECT_TRUE(used.count(e)) << e;
    EXPECT_TRUE(required.count("EXT_texture_webp")) << "a WebP-only texture (no PNG fallback)";
    EXPECT_EQ(modes, (std::set<std::string>{"ATTRIBUTES", "INDICES", "TRIANGLES"}));
    EXPECT_EQ(filters, (std::set<std::string>{"EXPONENTIAL", "NONE", "OCTAHEDRAL", "QUATERNION"}));
    EXPECT_GE(identical, 2);
    bool glb = false, gltf = false;
    for (const auto& c : cases) (c.file.ends_with(".glb") ? glb : gltf) = true;
    EXPECT_TRUE(glb && gltf) << "both containers";
}

// Effects on decoded meshes: the compressed effect scenes of scenes/ (object-linear texgen on a
// Draco mesh; per-vertex and per-fragment texture shading on meshopt octahedral normals) render
// like the uncompressed scenes they were made from, within the lossy bound.
class CompressedEffectScene : public GpuTest, public ::testing::WithParamInterface<std::pair<const char*, const char*>> {};

TEST_P(CompressedEffectScene, RendersLikeTheUncompressedScene) {
    const auto [compressed, plain] = GetParam();
    RenderSettings settings;
    settings.width = 320;
    settings.height = 240;
    const Rendered a = render(std::string("scenes/") + compressed, settings);
    const Rendered b = render(std::string("scenes/") + plain, settings);
    EXPECT_EQ(a.plan.describe(), b.plan.describe()) << "the same effects are planned";
    ASSERT_GT(nonBackgroundShare(b.image), 0.05);
    const CompareResult r = compareImages(a.image, b.image);
    EXPECT_GE(r.psnr, kLossyMinPsnr) << compressed << " against " << plain << ": " << r.describe();
    std::cout << compressed << ": " << r.describe() << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Compressed, CompressedEffectScene,
    ::testing::Values(std::make_pair("effect_compressed_texgen.glb", "texgen_object_linear_contours.gltf"),
                      std::make_pair("effect_compressed_texture_shading.glb", "effect_texture_shading.gltf")),
    [](const auto& info) { return info.index == 0 ? std::string("texgen_draco") : std::string("texture_shading_meshopt"); });

// --stats counts the instanced draws: gt_instance.glb draws three spheres and three tori
// (tools/dev/make-compressed-corpus.sh) as one instanced draw each.
TEST(CompressedCorpusStats, InstancedDrawsAreCountedInStats) {
    const std::string stats = outputDir() + "/compressed_instance_stats.json";
    const CommandResult r =
        runCommand(binary("obscura-render") + " --width 64 --height 48 " + sourcePath(kFolder + "gt_instance.glb") + " -o " +
                   outputDir() + "/compressed_instance.png --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(stats);
    const json j = json::parse(in);
    ASSERT_TRUE(j.contains("geometry")) << j.dump();
    EXPECT_EQ(j["geometry"]["instanced_draws"], 2) << j["geometry"].dump();
    EXPECT_EQ(j["geometry"]["instances_in_instanced_draws"], 6) << j["geometry"].dump();
    EXPECT_EQ(j["geometry"]["mesh_instances"], 8) << "ground, box, 3 spheres, 3 tori: " << j["geometry"].dump();
    EXPECT_EQ(j["geometry"]["draws_per_pass"], 4) << "ground, box and the two instanced batches: " << j["geometry"].dump();
}

} // namespace
} // namespace obscura::test
