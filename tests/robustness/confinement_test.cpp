// URIs may only reach files inside the scene's folder, after symlinks are resolved, unless
// --allow-outside names the folder; paths are never shell-expanded. Also: hierarchies deep
// enough to overflow a recursive walk load fine.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "util/error.h"

namespace obscura::test {
namespace {
namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

CommandResult plan(const std::string& scene, const std::string& extra = "") {
    return runCommand(quoted(binary("obscura-render")) + " " + quoted(scene) + " --plan " + extra);
}

// A copy of tests/data/box_external.gltf in a fresh folder with buffers[0].uri replaced.
std::string boxWithBufferUri(const std::string& folderName, const std::string& uri) {
    const fs::path folder = fs::path(outputDir()) / folderName;
    fs::remove_all(folder);
    fs::create_directories(folder);
    std::ifstream in(sourcePath("tests/data/box_external.gltf"));
    auto doc = nlohmann::json::parse(in);
    doc["buffers"][0]["uri"] = uri;
    const fs::path file = folder / "scene.gltf";
    std::ofstream(file) << doc.dump(1);
    return file.string();
}

TEST(Confinement, DotDotUriIsRefusedWithoutAllowOutsideAndLoadsWithIt) {
    const std::string scene = sourcePath("tests/data/bad/uri_dotdot.gltf");
    const CommandResult refused = plan(scene);
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("outside the scene's folder"), std::string::npos) << refused.output;
    const CommandResult allowed = plan(scene, "--allow-outside " + quoted(sourcePath("tests/data/textures")));
    EXPECT_EQ(allowed.exitCode, 0) << allowed.output;
    EXPECT_NE(allowed.output.find("render plan:"), std::string::npos) << allowed.output;
}

TEST(Confinement, AllowOutsideRendersTheScene) {
    const std::string out = outputDir() + "/confinement_allowed.png";
    fs::remove(out);
    const CommandResult r =
        runCommand(quoted(binary("obscura-render")) + " " + quoted(sourcePath("tests/data/bad/uri_dotdot.gltf")) + " -o " +
                   quoted(out) + " --width 32 --height 32 --allow-outside " + quoted(sourcePath("tests/data/textures")));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
}

TEST(Confinement, AnotherAllowedFolderDoesNotLetThisOneIn) {
    const CommandResult r =
        plan(sourcePath("tests/data/bad/uri_dotdot.gltf"), "--allow-outside " + quoted(sourcePath("tests/data/bad")));
    EXPECT_EQ(r.exitCode, 1) << r.output;
}

TEST(Confinement, SymlinkOutOfTheFolderIsRefusedUnlessItsTargetFolderIsAllowed) {
    const std::string scene = sourcePath("tests/data/bad/uri_symlink_out.gltf");
    ASSERT_TRUE(fs::is_symlink(sourcePath("tests/data/bad/escape_link.png"))) << "git keeps the symlink; regenerate tests/data";
    EXPECT_EQ(plan(scene).exitCode, 1);
    const CommandResult allowed = plan(scene, "--allow-outside " + quoted(sourcePath("tests/data/textures")));
    EXPECT_EQ(allowed.exitCode, 0) << allowed.output;
}

TEST(Confinement, AbsoluteUriLoadsOnlyInsideAnAllowedFolder) {
    const std::string bin = fs::canonical(sourcePath("tests/data/box_external.bin")).string();
    const std::string scene = boxWithBufferUri("confinement_absolute", bin);
    const CommandResult refused = plan(scene);
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("buffers[0].uri"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find("is an absolute path"), std::string::npos) << refused.output;
    const CommandResult allowed = plan(scene, "--allow-outside " + quoted(sourcePath("tests/data")));
    EXPECT_EQ(allowed.exitCode, 0) << allowed.output;
}

TEST(Confinement, LoadOptionsAllowedFoldersIsWhatAllowOutsideSets) {
    const std::string scene = sourcePath("tests/data/bad/uri_dotdot.gltf");
    EXPECT_THROW(scene::loadScene(scene), InputError);
    scene::LoadOptions options;
    options.allowedFolders.push_back(sourcePath("tests/data/textures"));
    const scene::Scene s = scene::loadScene(scene, options);
    EXPECT_EQ(s.images.size(), 1u);
}

TEST(Confinement, UrisAreNeverShellExpanded) {
    const fs::path marker = fs::path(outputDir()) / "confinement_shell_marker";
    fs::remove(marker);
    for (const std::string& uri :
         std::vector<std::string>{"~/box_external.bin", "$HOME/box_external.bin", "$(touch " + marker.string() + ").bin",
                                  "`touch " + marker.string() + "`.bin", "box_*.bin"}) {
        const std::string scene = boxWithBufferUri("confinement_shell", uri);
        fs::copy_file(sourcePath("tests/data/box_external.bin"), fs::path(scene).parent_path() / "box_external.bin");
        const CommandResult r = plan(scene);
        EXPECT_EQ(r.exitCode, 1) << uri << "\n" << r.output;
        EXPECT_NE(r.output.find("no such file"), std::string::npos) << uri << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(marker)) << "a URI was run through a shell";
}

TEST(Robustness, NodeChainOfAHundredThousandLevelsLoadsWithoutOverflowingTheStack) {
    std::ifstream in(sourcePath("tests/data/box.gltf"));
    auto doc = nlohmann::json::parse(in);
    const int depth = 100000;
    doc["nodes"] = nlohmann::json::array();
    for (int i = 0; i < depth; ++i) {
        nlohmann::json node = {{"translation", {0.001, 0, 0}}};
        if (i + 1 < depth)
            node["children"] = {i + 1};
        else
            node["mesh"] = 0;
        doc["nodes"].push_back(node);
    }
    doc["scenes"] = {{{"nodes", {0}}}};
    const fs::path file = fs::path(outputDir()) / "deep_chain.gltf";
    std::ofstream(file) << doc.dump();
    const scene::Scene s = scene::loadScene(file);
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_NEAR(s.instances[0].world[3].x, 100.0f, 0.1f);
    EXPECT_TRUE(s.cameras.empty());
}

} // namespace
} // namespace obscura::test
