// obscura-render on the command line. The output size when --width/--height are not both given: the missing side follows the
// camera's aspectRatio, the width defaulting to 1024 (docs/scene-format.md). Expected sizes
// are the arithmetic of that rule; the PNG written is read back for its size.
#include <gtest/gtest.h>

#include "contract/contract_scenes.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

std::string sceneWithAspect(const std::string& name, double aspect) {
    ContractScene s(name, glm::dmat3(1.0), 0.8, aspect, {0, 0, -3});
    if (aspect <= 0) s.doc["cameras"][0]["perspective"].erase("aspectRatio");
    return s.write();
}

// "output: WxH" from --plan.
std::string plannedSize(const std::string& scene, const std::string& options) {
    const auto r = runCommand(binary("obscura-render") + " " + scene + " --plan " + options);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto at = r.output.find("output: ");
    if (at == std::string::npos) return "no output line in: " + r.output;
    return r.output.substr(at + 8, r.output.find('\n', at) - at - 8);
}

TEST(OutputSize, MissingSideFollowsTheCamerasAspectRatio) {
    const std::string wide = sceneWithAspect("size_wide", 16.0 / 9.0);
    EXPECT_EQ(plannedSize(wide, ""), "1024x576"); // 1024 / (16/9)
    EXPECT_EQ(plannedSize(wide, "--width 640"), "640x360");
    EXPECT_EQ(plannedSize(wide, "--height 90"), "160x90");
    EXPECT_EQ(plannedSize(wide, "--width 100 --height 100"), "100x100"); // given in full: as given
    const std::string tall = sceneWithAspect("size_tall", 0.5);
    EXPECT_EQ(plannedSize(tall, ""), "1024x2048");
    const std::string none = sceneWithAspect("size_none", 0);
    EXPECT_EQ(plannedSize(none, ""), "1024x1024"); // no aspectRatio: square
    EXPECT_EQ(plannedSize(none, "--height 300"), "300x300");
}

TEST(OutputSize, TheWrittenImageHasThatSize) {
    const std::string wide = sceneWithAspect("size_written", 2.0);
    const std::string out = outputDir() + "/contract_size_written/out.png";
    const auto r = runCommand(binary("obscura-render") + " " + wide + " --width 96 -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image img = readPng(out);
    EXPECT_EQ(img.width, 96u);
    EXPECT_EQ(img.height, 48u);
}

} // namespace
} // namespace obscura::test

namespace obscura::test {
namespace {

// --plan names the background and whether the background pipeline exists; --background's
// bad values and an environment without a source are refused with exit 1.
TEST(BackgroundOnTheCommandLine, PlanShowsItAndBadValuesAreRefused) {
    ContractScene s("cli_background", glm::dmat3(1.0), 0.8, 1.0, {0, 0, -3});
    s.environment({{"source", {{"procedural", "sky"}}}});
    const std::string sky = s.write();
    auto plan = [&](const std::string& scene, const std::string& options) {
        return runCommand(binary("obscura-render") + " " + scene + " --plan " + options);
    };
    auto r = plan(sky, "");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("background: environment (procedural sky, the background pipeline"), std::string::npos) << r.output;
    r = plan(sky, "--color legacy");
    EXPECT_NE(r.output.find("background: [0, 0, 0, 1] (the clear colour)"), std::string::npos) << r.output;
    r = plan(sky, "--color legacy --background 0.25,0.5,1,1");
    EXPECT_NE(r.output.find("background: [0.25, 0.5, 1, 1] (the clear colour)"), std::string::npos) << r.output;
    for (const std::string bad : {"1,2", "green", "0,0,0,2", "-1,0,0,1", "1,1,1,1,1"}) {
        r = plan(sky, "--background " + bad);
        EXPECT_EQ(r.exitCode, 1) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("--background"), std::string::npos) << r.output;
    }
    ContractScene plainScene("cli_background_plain", glm::dmat3(1.0), 0.8, 1.0, {0, 0, -3});
    r = plan(plainScene.write(), "--background environment");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("--background environment"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("has no OBSCURA_environment"), std::string::npos) << r.output;
}

} // namespace
} // namespace obscura::test
