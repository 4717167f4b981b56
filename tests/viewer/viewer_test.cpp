// obscura-view as a user runs it, in a real window on a private Xvfb, on lavapipe with the
// validation layer on (tests/support/test_main.cpp sets VK_ICD_FILENAMES and
// OBSCURA_VALIDATION=1, and the viewer exits 3 on any validation message).
// Screenshots are compared with obscura-render by the render tests' metric
// (tests/support/image_compare.h: mean |d| <= 0.5, <= 0.2 % of pixels with d > 8).
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "xvfb_display.h"

namespace obscura::test {
namespace {

const std::string kScene = "scenes/showcase.gltf";

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        xvfb_ = std::make_unique<XvfbDisplay>();
        if (!xvfb_->running()) GTEST_SKIP() << "no X server for the viewer: " << xvfb_->error();
    }

    // Runs obscura-view with `arguments` on the showcase; a script given as text is written to a file.
    CommandResult view(const std::string& name, const std::string& arguments, const std::string& script = "") {
        std::string command = xvfb_->environment() + binary("obscura-view") + " " + sourcePath(kScene) + " " + arguments;
        if (!script.empty()) {
            const std::string file = outputDir() + "/viewer_" + name + ".script";
            std::ofstream(file) << script;
            command += " --script " + file;
        }
        return runCommand(command);
    }

    std::string shot(const std::string& name) const { return outputDir() + "/viewer_" + name + ".png"; }

    // The same scene, camera and size through obscura-render.
    Rgba8Image offscreen(uint32_t width, uint32_t height) {
        const std::string out = outputDir() + "/viewer_reference_" + std::to_string(width) + "x" + std::to_string(height) + ".png";
        const auto r = runCommand(binary("obscura-render") + " " + sourcePath(kScene) + " --camera 0 --width " +
                                  std::to_string(width) + " --height " + std::to_string(height) + " -o " + out);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return readPng(out);
    }

    // Renders and screenshots a scripted run at 320x240 without the overlay.
    Rgba8Image scripted(const std::string& name, const std::string& script, const std::string& extra = "") {
        const auto r = view(name, "--width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot(name) + " " + extra, script);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(r.output.find("validation error"), std::string::npos) << r.output;
        return r.exitCode == 0 ? readPng(shot(name)) : Rgba8Image{};
    }

    static ::testing::AssertionResult matches(const Rgba8Image& actual, const Rgba8Image& expected, const std::string& name) {
        const CompareResult c = compareImages(actual, expected);
        if (c.passed) return ::testing::AssertionSuccess() << c.describe();
        writePng(outputDir() + "/viewer_" + name + ".actual.png", actual);
        if (c.sizeMatches) writePng(outputDir() + "/viewer_" + name + ".diff.png", diffImage(actual, expected));
        return ::testing::AssertionFailure() << name << " differs from obscura-render: " << c.describe();
    }

    // "Visibly different": fails the render-test tolerance by a wide margin.
    static ::testing::AssertionResult differs(const Rgba8Image& a, const Rgba8Image& b) {
        const CompareResult c = compareImages(a, b);
        if (c.sizeMatches && !c.passed && c.meanError > 1.0 && c.outlierShare > 0.01)
            return ::testing::AssertionSuccess() << c.describe();
        return ::testing::AssertionFailure() << "the pictures are (nearly) the same: " << c.describe();
    }

    std::unique_ptr<XvfbDisplay> xvfb_;
};

TEST_F(Viewer, ScreenshotMatchesTheOffscreenRender) {
    const auto r = view("frames", "--width 320 --height 240 --camera 0 --no-overlay --frames 3 --screenshot " + shot("frames"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("validation messages: 0"), std::string::npos) << "the suite runs the viewer with validation on\n"
                                                                         << r.output;
    const Rgba8Image image = readPng(shot("frames"));
    ASSERT_EQ(image.width, 320u);
    ASSERT_EQ(image.height, 240u);
    EXPECT_GT(nonBackgroundShare(image), 0.2) << "the presented image is (nearly) blank";
    EXPECT_TRUE(matches(image, offscreen(320, 240), "frames"));
}

TEST_F(Viewer, ResizeDuringTheRunLeavesNoValidationMessage) {
    const std::string script = "frame\nresize 400 300\nframe 2\nresize 160 120\nframe\nresize 200 150\n";
    const auto r = view("resize", "--width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot("resize"), script);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("validation messages: 0"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("validation "), r.output.find("validation messages: 0")) << "a validation message:\n" << r.output;
    const Rgba8Image image = readPng(shot("resize"));
    ASSERT_EQ(image.width, 200u) << "the swapchain did not follow the window";
    ASSERT_EQ(image.height, 150u);
    // The renderer was rebuilt at the new size and aspect: the same picture as obscura-render's.
    EXPECT_TRUE(matches(image, offscreen(200, 150), "resize"));
}

TEST_F(Viewer, TextureToggleChangesThePictureAndTogglingBackRestoresIt) {
    const Rgba8Image reference = offscreen(320, 240);
    const Rgba8Image off = scripted("toggle_off", "frame\nkey T\n");
    EXPECT_TRUE(differs(off, reference)) << "key T (base colour textures off) did not change the picture";
    const Rgba8Image back = scripted("toggle_back", "key T\nframe\nkey T\n");
    EXPECT_TRUE(matches(back, reference, "toggle_back"));
}

TEST_F(Viewer, OrbitMovesTheCameraAndTheCameraKeyRestoresIt) {
    const Rgba8Image reference = offscreen(320, 240);
    const Rgba8Image orbited = scripted("orbit", "orbit 40 0\nframe\nzoom 0.8\npan 10 5\n");
    EXPECT_TRUE(differs(orbited, reference)) << "orbit/zoom/pan did not move the camera";
    const Rgba8Image restored = scripted("orbit_restored", "orbit 40 10\nframe\nkey 1\n");
    EXPECT_TRUE(matches(restored, reference, "orbit_restored")) << "key 1 should select the scene's camera 0";
}

TEST_F(Viewer, LightKeyTurnsTheFirstLight) {
    EXPECT_TRUE(differs(scripted("light", "key L\nkey L\nkey L\n"), offscreen(320, 240)));
}

TEST_F(Viewer, OverlayIsDrawnOverThePicture) {
    const auto r = view("overlay", "--width 320 --height 240 --camera 0 --frames 2 --screenshot " + shot("overlay"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(differs(readPng(shot("overlay")), offscreen(320, 240))) << "the ImGui overlay drew nothing";
}

TEST_F(Viewer, PrintsTheFrameRate) {
    const auto r = view("fps", "--width 160 --height 120 --frames 12 --print-fps --no-overlay");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("obscura-view: fps "), std::string::npos) << r.output;
}

// Bad input is reported before any window opens, so these run without a display.
TEST(ViewerCli, BadInputAndUsageExitBeforeOpeningAWindow) {
    const std::string viewer = "env -u DISPLAY " + binary("obscura-view");
    const auto missing = runCommand(viewer + " /nonexistent/scene.gltf --frames 1");
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("/nonexistent/scene.gltf"), std::string::npos) << missing.output;

    const std::string script = outputDir() + "/viewer_bad.script";
    std::ofstream(script) << "frame\norbit 10\n";
    const auto badScript = runCommand(viewer + " " + sourcePath(kScene) + " --script " + script);
    EXPECT_EQ(badScript.exitCode, 1) << badScript.output;
    EXPECT_NE(badScript.output.find("viewer_bad.script:2"), std::string::npos) << "the message names file and line\n"
                                                                              << badScript.output;

    EXPECT_EQ(runCommand(viewer + " " + sourcePath(kScene) + " --width banana").exitCode, 2);
    EXPECT_EQ(runCommand(viewer + " " + sourcePath(kScene) + " --screenshot x.png").exitCode, 2);
}

TEST(ViewerCli, NoDisplayIsADeviceFailure) {
    const auto r = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + binary("obscura-view") + " " + sourcePath(kScene) + " --frames 1");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("DISPLAY"), std::string::npos) << "the message should say what is missing\n" << r.output;
}

} // namespace
} // namespace obscura::test
