// Each preset of obscura-scene apply on files Obscura did not write (the equivalents of the
// Khronos sample assets in tests/data/pbr/, a glTF Transform GLB with Draco, a gltfpack GLB with
// meshopt and quantization): the output passes the Khronos glTF validator and the loader (the
// OBSCURA_* JSON Schemas), renders, and draws what the same technique written by hand into the
// same file draws (the render tests' metric, engine/image/image_compare.h), and not what the
// file drew before.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_document.h"
#include "image/image_compare.h"
#include "image/image_io.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

using presets::Json;

// The technique as a scene's author writes it by hand (docs/extensions/*/README.md, the scenes of
// scenes/): what goes on each chosen material and into OBSCURA_environment. "IMAGE" is replaced
// by the texture of the image the test gives, "PICTURE" by the image itself.
struct HandWritten {
    const char* material;    // the material's extensions
    const char* environment; // OBSCURA_environment, or ""
    const char* image;       // an image file the technique samples (source path), or ""
    bool clampImage = false; // the image's sampler clamps to its edge (a projector's: no repeats beside the frustum)
};

struct Case {
    std::string name;
    std::string preset;
    std::string settings; // obscura-scene's command line after --preset
    HandWritten hand;
};

const char* kSky = R"({"source": {"procedural": "sky"}, "sphereMap": {"size": 256}})";

const std::vector<Case>& cases() {
    static const std::vector<Case> list = {
        {"chrome_sphere",
         "chrome-sphere",
         "",
         {R"({"OBSCURA_texgen": {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}, "generated": "sphereMap", "combine": "REPLACE"}})",
          kSky, ""}},
        {"chrome_sphere_of_an_image",
         "chrome-sphere",
         "--environment " + sourcePath("scenes/textures/uvgrid.png"),
         {R"({"OBSCURA_texgen": {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}, "generated": "sphereMap", "combine": "REPLACE"}})",
          R"({"source": {"equirect": {"image": PICTURE}}, "sphereMap": {"size": 256}})", "scenes/textures/uvgrid.png"}},
        {"chrome_cube",
         "chrome-cube",
         "--map-size 128",
         {R"({"OBSCURA_texgen": {"s": {"mode": "REFLECTION_MAP"}, "t": {"mode": "REFLECTION_MAP"}, "r": {"mode": "REFLECTION_MAP"},
              "generated": "cubeMap", "combine": "REPLACE"}})",
          R"({"source": {"procedural": "sky"}, "cubeMap": {"size": 128}})", ""}},
        {"contours",
         "contours",
         "--plane 0,2,0,0 --spacing 0.1 --line-width 0.3",
         {R"({"OBSCURA_texgen": {"s": {"mode": "EYE_LINEAR", "plane": [0, 10, 0, 0]}, "t": {"mode": "EYE_LINEAR", "plane": [0, 0, 0, 0.5]},
              "eyePlaneSpace": "world", "generated": "stripes"}})",
          R"({"stripes": {"size": 256, "width": 0.3}})", ""}},
        {"texture_shading",
         "texture-shading",
         "--diffuse 0.75,0.3,0.25 --specular 0.9,0.9,0.9 --shininess 40 --evaluate vertex",
         {R"({"OBSCURA_texture_shading": {"model": "phong", "evaluate": "vertex", "ambient": [0.1, 0.1, 0.1], "diffuse": [0.75, 0.3, 0.25],
              "specular": [0.9, 0.9, 0.9], "shininess": 40}})",
          "", ""}},
        {"skin",
         "skin",
         "",
         {R"({"OBSCURA_texture_shading": {"model": "seeliger", "evaluate": "fragment", "ambient": [0.05, 0.03, 0.03], "diffuse": [0.9, 0.6, 0.5]}})",
          "", ""}},
        {"phong_map",
         "phong-map",
         "--shininess 40",
         {R"({"OBSCURA_texgen": {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}, "generated": "phongMap", "combine": "ADD"}})",
          R"({"phongMap": {"size": 256, "shininess": 40, "specular": [1, 1, 1]}})", ""}},
        {"bump",
         "bump",
         "--height " + sourcePath("scenes/textures/height_studs.png") + " --scale 0.04",
         {R"({"OBSCURA_bump": {"heightTexture": {"index": IMAGE}, "scale": 0.04}})", "", "scenes/textures/height_studs.png"}},
        // The projector at (0, 0.5, 5) looking at (0, 0.5, 0), tan(fov / 2) = 0.2, square image: by
        // hand, s q = 2.5 x - 0.5 z + 2.5, t q = -2.5 y - 0.5 z + 3.75, q = 5 - z (world planes).
        {"projective",
         "projective",
         "--image " + sourcePath("tests/data/textures/quadrants.png") +
             " --projector-position 0,0.5,5 --projector-target 0,0.5,0 --projector-fov 22.619864948040426",
         {R"({"OBSCURA_texgen": {"eyePlaneSpace": "world", "texture": {"index": IMAGE},
              "s": {"mode": "EYE_LINEAR", "plane": [2.5, 0, -0.5, 2.5]}, "t": {"mode": "EYE_LINEAR", "plane": [0, -2.5, -0.5, 3.75]},
              "q": {"mode": "EYE_LINEAR", "plane": [0, 0, -1, 5]}}})",
          "", "tests/data/textures/quadrants.png", true}},
    };
    return list;
}

struct Sample {
    std::string name;
    std::string file;           // under tests/data
    std::string targets;        // obscura-scene's --material / --mesh arguments ("" : every material)
    std::vector<int> materials; // the materials those name, for the hand-written copy
    std::string skip;           // a preset the sample cannot take (refused, tested apart)
};

const std::vector<Sample>& samples() {
    static const std::vector<Sample> list = {
        {"punctual_lights", "pbr/punctual_lights.gltf", "--material ball", {1}, ""},
        {"gltf_transform_draco", "compressed/gt_draco_edgebreaker.glb", "", {0, 1, 2, 3}, ""},
        {"gltfpack_meshopt", "compressed/pack_cc.glb", "--material 1 --material gold", {1, 2}, "bump"},
    };
    return list;
}

std::string shellQuote(const std::string& s) { return "'" + s + "'"; }

// The hand-written scene: the sample with the technique's objects written into it.
void writeHandWritten(const std::string& sampleFile, const Sample& sample, const HandWritten& hand, const std::string& out) {
    presets::GltfDocument doc = presets::readGltfDocument(sampleFile);
    presets::relocateGltfDocument(doc, std::filesystem::path(out).parent_path());
    std::string material = hand.material, environment = hand.environment;
    if (*hand.image) {
        Json& images = presets::arrayMember(doc.json, "images");
        images.push_back(Json{{"uri", std::filesystem::path(hand.image).filename().string()}});
        Json& textures = presets::arrayMember(doc.json, "textures");
        textures.push_back(Json{{"source", images.size() - 1}});
        if (hand.clampImage) {
            Json& samplers = presets::arrayMember(doc.json, "samplers");
            samplers.push_back(Json::parse(R"({"wrapS": 33071, "wrapT": 33071})"));
            textures.back()["sampler"] = samplers.size() - 1;
        }
        std::filesystem::copy_file(sourcePath(hand.image),
                                   std::filesystem::path(out).parent_path() / std::filesystem::path(hand.image).filename(),
                                   std::filesystem::copy_options::overwrite_existing);
        if (material.find("IMAGE") != std::string::npos)
            material.replace(material.find("IMAGE"), 5, std::to_string(textures.size() - 1));
        if (environment.find("PICTURE") != std::string::npos)
            environment.replace(environment.find("PICTURE"), 7, std::to_string(images.size() - 1));
    }
    const Json extensions = Json::parse(material);
    for (const int m : sample.materials)
        for (const auto& [name, value] : extensions.items()) {
            doc.json["materials"][size_t(m)]["extensions"][name] = value;
            presets::useExtension(doc, name);
        }
    if (!environment.empty()) {
        doc.json["extensions"]["OBSCURA_environment"] = Json::parse(environment);
        presets::useExtension(doc, "OBSCURA_environment");
    }
    presets::writeGltfDocument(doc, out);
}

Rgba8Image render(const std::string& scene, const std::string& png) {
    const auto r = runCommand(binary("obscura-render") + " " + shellQuote(scene) + " -o " + shellQuote(png) + " --width 256");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r.exitCode == 0 ? readPng(png) : Rgba8Image{};
}

struct Param {
    Case preset;
    Sample sample;
};

std::vector<Param> params() {
    std::vector<Param> out;
    for (const auto& s : samples())
        for (const auto& c : cases())
            if (c.preset != s.skip) out.push_back({c, s});
    return out;
}

void PrintTo(const Param& p, std::ostream* os) { *os << p.preset.preset << " on " << p.sample.file; }

class PresetOnSample : public ::testing::TestWithParam<Param> {};

TEST_P(PresetOnSample, ValidatesRendersAndMatchesTheHandWrittenScene) {
    const Case& c = GetParam().preset;
    const Sample& s = GetParam().sample;
    const std::string ext = std::filesystem::path(s.file).extension().string();
    const std::string base = outputDir() + "/presets/" + c.name + "_" + s.name;
    const std::string appliedDir = base + "/applied", handDir = base + "/hand";
    std::filesystem::remove_all(base);
    std::filesystem::create_directories(appliedDir);
    std::filesystem::create_directories(handDir);
    const std::string input = sourcePath("tests/data/" + s.file), applied = appliedDir + "/scene" + ext,
                      hand = handDir + "/scene" + ext;

    const auto apply = runCommand(binary("obscura-scene") + " apply " + shellQuote(input) + " -o " + shellQuote(applied) +
                                  " --preset " + c.preset + " " + s.targets + " " + c.settings);
    ASSERT_EQ(apply.exitCode, 0) << apply.output;
    // GLB in, GLB out.
    EXPECT_EQ(presets::readGltfDocument(applied).glb, ext == ".glb");

    // The loader reads it: every OBSCURA_* object passes its JSON Schema (valijson).
    EXPECT_NO_THROW(scene::loadScene(applied));

    // The Khronos glTF validator reports no error.
    const std::string modules = std::string(OBSCURA_BUILD_DIR) + "/node_modules";
    if (!std::filesystem::exists(modules + "/gltf-validator")) {
        ADD_FAILURE() << "no " << modules << "/gltf-validator (tools/run-tests.sh installs it)";
    } else {
        const auto v = runCommand("node " + sourcePath("tests/scenes/validate_scenes.js") + " " + modules + " " + appliedDir);
        EXPECT_EQ(v.exitCode, 0) << v.output;
    }

    writeHandWritten(input, s, c.hand, hand);
    const Rgba8Image before = render(input, base + "/before.png");
    const Rgba8Image after = render(applied, base + "/applied.png");
    const Rgba8Image byHand = render(hand, base + "/hand.png");
    ASSERT_FALSE(after.pixels.empty());
    ASSERT_FALSE(byHand.pixels.empty());
    const CompareResult same = compareImages(after, byHand);
    EXPECT_TRUE(same.passed) << c.preset << " on " << s.file << " differs from the hand-written scene: " << same.explain({})
                             << " (" << base << ")";
    if (!same.passed) writePng(base + "/diff.png", diffImage(after, byHand));
    EXPECT_FALSE(compareImages(after, before).passed) << c.preset << " on " << s.file << " changed nothing in the picture";
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetOnSample, ::testing::ValuesIn(params()),
                         [](const auto& info) { return info.param.preset.name + "_" + info.param.sample.name; });

} // namespace
} // namespace obscura::test
