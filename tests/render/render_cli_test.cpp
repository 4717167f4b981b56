// obscura-render as a user runs it: exit codes, --stats keys, --plan, thread-count determinism.
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

std::string render() { return binary("obscura-render"); }

TEST(RenderCli, WritesPngAndStatsWithTheDocumentedKeys) {
    const std::string out = outputDir() + "/cli_showcase.png", stats = outputDir() + "/cli_showcase.json";
    auto r = runCommand(render() + " " + sourcePath("scenes/showcase.gltf") + " -o " + out +
                        " --width 320 --height 240 --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image image = readPng(out);
    EXPECT_EQ(image.width, 320u);
    EXPECT_EQ(image.height, 240u);
    EXPECT_GT(nonBackgroundShare(image), 0.2);
    std::ifstream in(stats);
    const auto j = nlohmann::json::parse(in);
    for (const char* key : {"device", "passes", "pipelines", "maps", "shaders", "timings_ms"})
        EXPECT_TRUE(j.contains(key)) << key;
    for (const char* key : {"load", "compile", "upload", "render", "readback", "total"})
        EXPECT_TRUE(j["timings_ms"].contains(key)) << key;
    EXPECT_TRUE(j["shaders"].contains("compiled") && j["shaders"].contains("cached"));
    ASSERT_FALSE(j["passes"].empty());
    EXPECT_EQ(j["passes"].back()["name"], "scene");
    EXPECT_EQ(j["passes"].back()["kind"], "graphics");
    EXPECT_TRUE(j["validation"]["enabled"].get<bool>()) << "the suite runs with OBSCURA_VALIDATION=1";
    EXPECT_EQ(j["validation"]["messages"], 0);
}

// Without --expect the PNG is written as the readback's bands of rows come (250 rows of 320:
// a band of 204 rows and one of 46); with --expect the image is read whole to be compared.
// Both give the same pixels: the second run compares against the first with no tolerance.
TEST(RenderCli, PngWrittenInBandsHoldsTheImageReadWhole) {
    const std::string banded = outputDir() + "/cli_banded.png", whole = outputDir() + "/cli_whole.png";
    const std::string scene = sourcePath("scenes/showcase.gltf") + " --width 320 --height 250";
    auto first = runCommand(render() + " " + scene + " -o " + banded);
    ASSERT_EQ(first.exitCode, 0) << first.output;
    auto second = runCommand(render() + " " + scene + " -o " + whole + " --expect " + banded +
                             " --tolerance mean=0,threshold=0,outliers=0");
    EXPECT_EQ(second.exitCode, 0) << second.output;
    EXPECT_TRUE(readPng(banded).pixels == readPng(whole).pixels);
    EXPECT_GT(nonBackgroundShare(readPng(banded)), 0.2);
}

TEST(RenderCli, SecondRunTakesShadersFromTheCache) {
    const std::string cache = outputDir() + "/cli_cache";
    runCommand("rm -rf " + cache);
    const std::string cmd = "OBSCURA_CACHE_DIR=" + cache + " " + render() + " " + sourcePath("scenes/showcase.gltf") + " -o " +
                            outputDir() + "/cli_cache.png --width 64 --height 64 --stats " + outputDir() + "/cli_cache.json";
    ASSERT_EQ(runCommand(cmd).exitCode, 0);
    auto first = nlohmann::json::parse(std::ifstream(outputDir() + "/cli_cache.json"));
    ASSERT_EQ(runCommand(cmd).exitCode, 0);
    auto second = nlohmann::json::parse(std::ifstream(outputDir() + "/cli_cache.json"));
    EXPECT_GT(first["shaders"]["compiled"].get<int>(), 0);
    EXPECT_EQ(first["shaders"]["cached"], 0);
    EXPECT_EQ(second["shaders"]["compiled"], 0);
    EXPECT_EQ(second["shaders"]["cached"], first["shaders"]["compiled"]);
}

TEST(RenderCli, ExitCodesForBadInputAndUsage) {
    auto missing = runCommand(render() + " /nonexistent/scene.gltf -o " + outputDir() + "/x.png");
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("/nonexistent/scene.gltf"), std::string::npos) << missing.output;
    auto usage = runCommand(render() + " --width banana");
    EXPECT_EQ(usage.exitCode, 2) << usage.output;
    auto noOutput = runCommand(render() + " " + sourcePath("scenes/showcase.gltf"));
    EXPECT_EQ(noOutput.exitCode, 2) << noOutput.output;
    auto badDevice =
        runCommand(render() + " " + sourcePath("scenes/showcase.gltf") + " -o " + outputDir() + "/x.png --device no-such-gpu");
    EXPECT_EQ(badDevice.exitCode, 3) << badDevice.output;
    EXPECT_NE(badDevice.output.find("no-such-gpu"), std::string::npos) << badDevice.output;
}

TEST(RenderCli, PlanPrintsWithoutRendering) {
    auto r = runCommand(render() + " " + sourcePath("scenes/showcase.gltf") + " --plan");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("render plan:"), std::string::npos);
    EXPECT_NE(r.output.find("scene (graphics)"), std::string::npos);
}

TEST(RenderCli, BatchModeRendersSeveralScenesInOneProcessSharingShaders) {
    const std::string a = outputDir() + "/batch_a.png", b = outputDir() + "/batch_b.png", c = outputDir() + "/batch_c.png";
    const std::string list = outputDir() + "/batch.list", stats = outputDir() + "/batch.json";
    std::ofstream(list) << "# scene output\n" << sourcePath("scenes/gltf_plain.gltf") << " " << c << "\n";
    auto r = runCommand(render() + " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + a + " " +
                        sourcePath("scenes/effect_skin_seeliger.gltf") + " -o " + b + " --list " + list +
                        " --width 96 --height 96 --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto j = nlohmann::json::parse(std::ifstream(stats));
    ASSERT_EQ(j["jobs"].size(), 3u);
    EXPECT_EQ(j["jobs"][1]["scene"], sourcePath("scenes/effect_skin_seeliger.gltf"));
    // The third job is the first scene again: every shader comes from this process's memory.
    EXPECT_EQ(j["jobs"][2]["shaders"]["compiled"], 0);
    EXPECT_EQ(j["jobs"][2]["shaders"]["cached"], 0);
    EXPECT_GT(j["jobs"][2]["shaders"]["reused"].get<int>(), 0);
    EXPECT_TRUE(readPng(a).pixels == readPng(c).pixels) << "the same scene renders the same in a batch";
    EXPECT_GT(nonBackgroundShare(readPng(b)), 0.2);
}

TEST(RenderCli, BatchModeNeedsAnOutputPerScene) {
    auto r = runCommand(render() + " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + outputDir() + "/x.png " +
                        sourcePath("scenes/showcase.gltf"));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    std::ofstream(outputDir() + "/bad.list") << "only-one-field\n";
    auto bad = runCommand(render() + " --list " + outputDir() + "/bad.list");
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("bad.list:1"), std::string::npos) << bad.output;
}

TEST(RenderCli, SteadyStateFramesAllocateNothing) {
    const std::string stats = outputDir() + "/steady.json";
    auto r = runCommand(render() + " " + sourcePath("scenes/showcase.gltf") + " -o " + outputDir() + "/steady.png" +
                        " --width 64 --height 64 --frames 4 --stats " + stats);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto j = nlohmann::json::parse(std::ifstream(stats));
    EXPECT_EQ(j["counters"]["frames"], 4);
    EXPECT_EQ(j["counters"]["steady_state_allocations"], 0);
    EXPECT_TRUE(j["timings_ms"].contains("steady_frame_median"));
}

TEST(RenderCli, SamePixelsWithOneAndTwoRasterizerThreads) {
    std::vector<Rgba8Image> images;
    for (int threads : {1, 2}) {
        const std::string out = outputDir() + "/cli_threads" + std::to_string(threads) + ".png";
        auto r = runCommand("LP_NUM_THREADS=" + std::to_string(threads) + " " + render() + " " +
                            sourcePath("scenes/showcase.gltf") + " -o " + out + " --width 256 --height 256");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        images.push_back(readPng(out));
    }
    // Measured bit-exact on lavapipe (Mesa 22.3): rasterization is tiled and per-pixel deterministic.
    EXPECT_TRUE(images[0].pixels == images[1].pixels) << compareImages(images[0], images[1]).describe();
}

// Without --device the loader is given lavapipe's driver alone (engine/vk/context.cpp): the
// dynamic linker's own trace (LD_DEBUG=files) shows which Vulkan drivers the process opened.
// With --device every installed driver is offered and the name picks among them, as for a GPU.
TEST(RenderCli, OnlyLavapipesDriverIsLoadedUnlessADeviceIsNamed) {
    auto driversOpened = [](const std::string& output) {
        std::set<std::string> drivers;
        std::istringstream lines(output);
        for (std::string line; std::getline(lines, line);) {
            const size_t at = line.find("file=");
            if (at == std::string::npos || line.find("dynamically loaded") == std::string::npos) continue;
            const std::string file = line.substr(at + 5, line.find_first_of(" \t[", at + 5) - at - 5);
            const std::string name = file.substr(file.rfind('/') + 1);
            if (name.rfind("libvulkan_", 0) == 0) drivers.insert(name);
        }
        return drivers;
    };
    const std::string scene = sourcePath("scenes/texgen_projective.gltf");
    const std::string env = "env -u VK_ICD_FILENAMES -u VK_DRIVER_FILES -u VK_ADD_DRIVER_FILES LD_DEBUG=files ";
    const std::string plain = outputDir() + "/cli_driver_default.png", named = outputDir() + "/cli_driver_named.png";
    auto r = runCommand(env + render() + " " + scene + " -o " + plain + " --width 128 --height 128");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(driversOpened(r.output), std::set<std::string>{"libvulkan_lvp.so"});
    auto n = runCommand(env + render() + " " + scene + " -o " + named + " --width 128 --height 128 --device llvmpipe");
    ASSERT_EQ(n.exitCode, 0) << n.output;
    EXPECT_TRUE(driversOpened(n.output).count("libvulkan_lvp.so"));
    EXPECT_TRUE(readPng(plain).pixels == readPng(named).pixels) << "the same device either way";
}

} // namespace
} // namespace obscura::test
