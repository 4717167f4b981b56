// What obscura-scene apply keeps, copies and refuses (tools/presets/): everything of the file that
// the preset does not write survives (other extensions, extras, buffers, the GLB's binary chunk),
// a mesh named alone gets its own copy of a shared material, and every bad argument is listed in
// one error with exit status 1.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gltf_document.h"
#include "presets.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "util/error.h"

namespace obscura::test {
namespace {

using presets::Json;

// Every member of `before` is in `after` unchanged, arrays as prefixes (a preset appends), except
// the OBSCURA_* members of an "extensions" object, and the members named in `mayChange`.
void expectKept(const Json& before, const Json& after, const std::string& path, const std::vector<std::string>& mayChange = {}) {
    if (before.is_object()) {
        ASSERT_TRUE(after.is_object()) << path;
        for (const auto& [key, value] : before.items()) {
            const bool isObscura =
                key.rfind("OBSCURA_", 0) == 0 && path.size() >= 10 && path.substr(path.size() - 10) == "extensions";
            if (isObscura || std::find(mayChange.begin(), mayChange.end(), path + "." + key) != mayChange.end()) continue;
            ASSERT_TRUE(after.contains(key)) << path << "." << key << " was dropped";
            expectKept(value, after[key], path + "." + key, mayChange);
        }
    } else if (before.is_array()) {
        ASSERT_TRUE(after.is_array()) << path;
        ASSERT_GE(after.size(), before.size()) << path << " lost items";
        for (size_t i = 0; i < before.size(); ++i)
            expectKept(before[i], after[i], path + "[" + std::to_string(i) + "]", mayChange);
    } else {
        EXPECT_EQ(before, after) << path << " changed";
    }
}

presets::PresetRequest request(presets::PresetKind kind) {
    presets::PresetRequest r;
    r.kind = kind;
    return r;
}

TEST(PresetDocument, KeepsEverythingElseOfAGltfFile) {
    const std::string file = sourcePath("tests/data/pbr/all_textures.gltf");
    presets::GltfDocument doc = presets::readGltfDocument(file);
    doc.json["extras"] = Json{{"author", "someone"}};
    doc.json["materials"][0]["extras"] = Json{{"note", 1}};
    doc.json["materials"][0]["extensions"]["VENDOR_other"] = Json{{"x", 2}};
    const Json before = doc.json;
    const scene::Scene scene = scene::loadScene(file);
    for (const auto kind : {presets::PresetKind::Bump, presets::PresetKind::ChromeSphere}) {
        presets::applyPreset(doc, scene, request(kind));
        expectKept(before, doc.json, "", {".materials[0].normalTexture"}); // bump replaces it
    }
    EXPECT_FALSE(doc.json["materials"][0].contains("normalTexture"));
    EXPECT_TRUE(doc.json["materials"][0]["extensions"].contains("OBSCURA_bump"));
    EXPECT_TRUE(doc.json["materials"][0]["extensions"].contains("OBSCURA_texgen"));
    EXPECT_EQ(doc.json["materials"][0]["extensions"]["VENDOR_other"], before["materials"][0]["extensions"]["VENDOR_other"]);
}

TEST(PresetDocument, KeepsTheBinaryChunkOfAGlbAndAppendsTheImageToIt) {
    const std::string file = sourcePath("tests/data/compressed/gt_webp_lossless.glb");
    presets::GltfDocument doc = presets::readGltfDocument(file);
    ASSERT_TRUE(doc.glb);
    const Json before = doc.json;
    const std::vector<uint8_t> chunk = doc.binaryChunk;
    presets::applyPreset(doc, scene::loadScene(file), request(presets::PresetKind::Projective));
    expectKept(before, doc.json, "", {".buffers[0].byteLength"}); // the chunk grew by the image
    ASSERT_GT(doc.binaryChunk.size(), chunk.size());
    EXPECT_TRUE(std::equal(chunk.begin(), chunk.end(), doc.binaryChunk.begin())) << "the binary chunk's bytes changed";
    const Json& image = doc.json["images"].back();
    EXPECT_TRUE(image.contains("bufferView") && !image.contains("uri")) << image.dump();
    EXPECT_EQ(doc.json["buffers"][0]["byteLength"].get<size_t>(), doc.binaryChunk.size());
    // It loads back from its bytes as a GLB.
    const std::vector<uint8_t> bytes = presets::serializeGltfDocument(doc);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "glTF");
    EXPECT_NO_THROW(scene::loadSceneFromMemory(bytes, "applied.glb", std::filesystem::path(file).parent_path()));
}

// Two meshes share material 0; mesh 1 has a primitive without a material.
Json twoMeshes() {
    return Json::parse(R"({"asset": {"version": "2.0"}, "materials": [{"name": "shared"}, {"name": "own"}],
        "meshes": [{"name": "a", "primitives": [{"attributes": {"POSITION": 0}, "material": 0}]},
                   {"name": "b", "primitives": [{"attributes": {"POSITION": 0}, "material": 0},
                                                {"attributes": {"POSITION": 0}, "material": 1},
                                                {"attributes": {"POSITION": 0}}]}]})");
}

TEST(PresetTargets, AMeshNamedAloneGetsACopyOfItsSharedMaterial) {
    presets::GltfDocument doc;
    doc.json = twoMeshes();
    presets::PresetRequest r = request(presets::PresetKind::Skin);
    r.targets.meshes = {"b"};
    const std::vector<int> written = presets::applyPreset(doc, scene::Scene{}, r).materials;
    const Json& materials = doc.json["materials"];
    ASSERT_EQ(materials.size(), 4u); // shared, own, the copy of shared, the default material
    EXPECT_FALSE(materials[0]["extensions"].contains("OBSCURA_texture_shading")) << "mesh a's material was changed";
    EXPECT_EQ(doc.json["meshes"][0]["primitives"][0]["material"], 0);
    EXPECT_EQ(doc.json["meshes"][1]["primitives"][0]["material"], 2);
    EXPECT_EQ(materials[2]["name"], "shared (copy)");
    EXPECT_EQ(doc.json["meshes"][1]["primitives"][1]["material"], 1); // not shared: written in place
    EXPECT_EQ(doc.json["meshes"][1]["primitives"][2]["material"], 3);
    EXPECT_EQ(written, (std::vector<int>{1, 2, 3}));
    for (const int m : written) EXPECT_TRUE(materials[size_t(m)]["extensions"].contains("OBSCURA_texture_shading")) << m;
}

TEST(PresetTargets, ByDefaultEveryMaterialAndTheMaterialLessPrimitives) {
    presets::GltfDocument doc;
    doc.json = twoMeshes();
    const std::vector<int> written =
        presets::applyPreset(doc, scene::Scene{}, request(presets::PresetKind::ChromeCube)).materials;
    EXPECT_EQ(written, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(doc.json["meshes"][1]["primitives"][2]["material"], 2);
    EXPECT_EQ(doc.json["extensions"]["OBSCURA_environment"]["source"], Json::parse(R"({"procedural": "sky"})"));
}

// Runs obscura-scene; returns its exit code and output.
CommandResult scene(const std::string& arguments) { return runCommand(binary("obscura-scene") + " " + arguments); }

TEST(PresetArguments, EveryBadArgumentIsListedInOneErrorWithExitStatus1) {
    const std::string out = outputDir() + "/presets/refused.gltf";
    const auto r = scene("apply " + sourcePath("tests/data/pbr/punctual_lights.gltf") + " -o " + out +
                         " --preset contours --spacing -1 --plane 0,0,0,1 --line-width wide --map-size 2.5 --shininess 3"
                         " --material nope --mesh 9 --combine BLEND --frobnicate");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    for (const char* expected :
         {"9 problems with preset contours", "--spacing: expected a number > 0, got -1", "--plane: the normal (A, B, C) is zero",
          "--line-width: expected a number, got 'wide'", "--map-size: expected an integer 1..16384, got 2.5",
          "--shininess: not a setting of contours", "--material 'nope': no material of that name (named: 'floor', 'ball'",
          "--mesh 9: the file has 2 meshes (0..1)", "--combine: expected MODULATE, REPLACE, DECAL or ADD, got 'BLEND'",
          "'--frobnicate': not an argument"})
        EXPECT_NE(r.output.find(expected), std::string::npos) << "missing \"" << expected << "\" in:\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "a refused preset wrote its output";
}

TEST(PresetArguments, RefusesWhatCannotWork) {
    const std::string gltf = sourcePath("tests/data/pbr/punctual_lights.gltf"), out = outputDir() + "/presets/refused";
    struct Refusal {
        std::string arguments, message;
    };
    for (const auto& [arguments, message] : std::vector<Refusal>{
             {"apply " + gltf + " -o " + out + ".gltf --preset chromey", "unknown preset 'chromey' (expected chrome-sphere,"},
             {"apply " + gltf + " -o " + out + ".glb --preset skin", "write the same kind (.gltf)"},
             {"apply " + gltf + " -o " + out + ".png --preset skin", "expected a .gltf or .glb file name"},
             {"apply " + sourcePath("tests/data/compressed/pack_cc.glb") + " -o " + out + ".glb --preset bump",
              "meshes[0].primitives[1]: bump needs TEXCOORD_0"},
             {"apply " + gltf + " -o " + out + ".gltf --preset bump --height " + sourcePath("README.md"),
              "is not a PNG or JPEG image"},
             {"apply " + gltf + " -o " + out + ".gltf --preset projective --projector-position 0,1,0 --projector-target 0,0,0",
              "--projector-up: parallel to the direction the projector looks in"},
             {"apply " + gltf + " -o " + out + ".gltf --preset chrome-sphere --environment /no/such.png",
              "cannot open the image"},
             {"apply " + gltf + " --preset skin", "-o"},
         }) {
        const auto r = scene(arguments);
        EXPECT_EQ(r.exitCode, 1) << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << "missing \"" << message << "\" in:\n" << r.output;
    }
}

} // namespace
} // namespace obscura::test
