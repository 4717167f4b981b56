// obscura-view as a user runs it, in a real window on a private Xvfb, on lavapipe with the
// validation layer on (tests/support/test_main.cpp sets VK_ICD_FILENAMES and
// OBSCURA_VALIDATION=1, and the viewer exits 3 on any validation message).
// Screenshots are compared with obscura-render by the render tests' metric
// (tests/support/image_compare.h: mean |d| <= 0.5, <= 0.2 % of pixels with d > 8).
// The viewer presents through MIT-SHM on lavapipe under Xvfb by default; the tests of
// ViewerOnBothPaths and ViewerOnScreen run on that path and on the swapchain path.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "image/srgb.h"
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
        std::string command = xvfb_->environment() + binary("obscura-view") + " " + sourcePath(scene_) + " " + arguments;
        if (!presentPath_.empty()) command += " --present-path " + presentPath_;
        if (!script.empty()) {
            const std::string file = outputDir() + "/viewer_" + name + ".script";
            std::ofstream(file) << script;
            command += " --script " + file;
        }
        return runCommand(command);
    }

    std::string shot(const std::string& name) const { return outputDir() + "/viewer_" + name + ".png"; }

    // The same scene, camera and size through obscura-render.
    Rgba8Image offscreen(uint32_t width, uint32_t height, const std::string& extra = "") {
        const std::string out = outputDir() + "/viewer_reference_" + std::to_string(width) + "x" + std::to_string(height) +
                                (extra.empty() ? "" : "_" + std::to_string(std::hash<std::string>{}(extra))) + ".png";
        const auto r = runCommand(binary("obscura-render") + " " + sourcePath(kScene) + " --camera 0 --width " +
                                  std::to_string(width) + " --height " + std::to_string(height) + " -o " + out + " " + extra);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return readPng(out);
    }

    // Renders and screenshots a scripted run at 320x240 without the overlay.
    Rgba8Image scripted(const std::string& name, const std::string& script, const std::string& extra = "") {
        const auto r =
            view(name, "--width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot(name) + " " + extra, script);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(r.output.find("validation error"), std::string::npos) << r.output;
        return r.exitCode == 0 ? readPng(shot(name)) : Rgba8Image{};
    }

    // `image` scaled to width x height as vkCmdBlitImage does with VK_FILTER_LINEAR on an sRGB
    // image: each destination pixel centre maps to source coordinate (x + 0.5) * sw / dw,
    // sampled bilinearly (clamp to edge) on the decoded linear values, then encoded.
    static Rgba8Image upscaledLinear(const Rgba8Image& image, uint32_t width, uint32_t height) {
        auto decode = [](uint8_t v) { return srgbDecode(v / 255.0); };
        auto encode = [](double v) { return uint8_t(std::lround(255.0 * srgbEncode(v))); };
        Rgba8Image out{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x) {
                const double u = (x + 0.5) * image.width / width - 0.5, v = (y + 0.5) * image.height / height - 0.5;
                const int iu = int(std::floor(u)), iv = int(std::floor(v));
                const double fu = u - iu, fv = v - iv;
                for (int c = 0; c < 4; ++c) {
                    auto at = [&](int i, int j) {
                        i = std::clamp(i, 0, int(image.width) - 1);
                        j = std::clamp(j, 0, int(image.height) - 1);
                        const uint8_t t = image.pixels[(size_t(j) * image.width + size_t(i)) * 4 + size_t(c)];
                        return c == 3 ? t / 255.0 : decode(t);
                    };
                    const double value = (1 - fv) * ((1 - fu) * at(iu, iv) + fu * at(iu + 1, iv)) +
                                         fv * ((1 - fu) * at(iu, iv + 1) + fu * at(iu + 1, iv + 1));
                    out.pixels[(size_t(y) * width + x) * 4 + size_t(c)] =
                        c == 3 ? uint8_t(std::lround(255.0 * value)) : encode(value);
                }
            }
        return out;
    }

    // obscura-render's picture of the scene with its first light node turned `degrees` about
    // world +Y (the copy and its textures go to the test output folder).
    Rgba8Image offscreenWithFirstLightTurned(double degrees, uint32_t width, uint32_t height) {
        const std::filesystem::path dir = outputDir() + "/viewer_light_scene";
        std::filesystem::create_directories(dir);
        const std::filesystem::path source = sourcePath(kScene);
        std::filesystem::copy(source.parent_path() / "textures", dir / "textures",
                              std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
        nlohmann::json j = nlohmann::json::parse(std::ifstream(source));
        bool turned = false;
        for (auto& node : j["nodes"]) {
            if (!node.contains("extensions") || !node["extensions"].contains("KHR_lights_punctual")) continue;
            // q' = q_y(a) q, quaternions (x, y, z, w): the node's world rotation turned about +Y.
            const std::vector<double> r = node.value("rotation", std::vector<double>{0, 0, 0, 1});
            const double h = degrees * M_PI / 360.0, py = std::sin(h), pw = std::cos(h);
            node["rotation"] = {pw * r[0] + py * r[2], pw * r[1] + py * r[3], pw * r[2] - py * r[0], pw * r[3] - py * r[1]};
            turned = true;
            break;
        }
        EXPECT_TRUE(turned) << kScene << " has no light node";
        const std::string scene = (dir / "turned_light.gltf").string(), out = (dir / "turned_light.png").string();
        std::ofstream(scene) << j.dump();
        const auto r = runCommand(binary("obscura-render") + " " + scene + " --camera 0 --width " + std::to_string(width) +
                                  " --height " + std::to_string(height) + " -o " + out);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return readPng(out);
    }

    static ::testing::AssertionResult matches(const Rgba8Image& actual, const Rgba8Image& expected, const std::string& name,
                                              const CompareTolerance& tolerance = {}) {
        const CompareResult c = compareImages(actual, expected, tolerance);
        std::cout << "[viewer] " << name << " against its expected picture: " << c.describe() << "\n";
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
    std::string presentPath_;    // --present-path; empty: the viewer's choice
    std::string scene_ = kScene; // what view() opens
};

// "present path: NAME" as the viewer prints it at start.
::testing::AssertionResult presentedBy(const std::string& output, const std::string& path) {
    if (output.find("obscura-view: present path: " + path + " (") != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "not presented by the " << path << " path:\n" << output;
}

// The tests that exercise presenting, once per path (--present-path shm and swapchain).
class ViewerOnBothPaths : public Viewer, public ::testing::WithParamInterface<std::string> {
protected:
    void SetUp() override {
        Viewer::SetUp();
        presentPath_ = GetParam();
    }
    std::string named(const std::string& name) const { return name + "_" + GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(PresentPaths, ViewerOnBothPaths, ::testing::Values("shm", "swapchain"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST_P(ViewerOnBothPaths, ScreenshotMatchesTheOffscreenRender) {
    const std::string name = named("frames");
    const auto r = view(name, "--width 320 --height 240 --camera 0 --no-overlay --frames 3 --screenshot " + shot(name));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(presentedBy(r.output, GetParam()));
    EXPECT_NE(r.output.find("validation messages: 0"), std::string::npos) << "the suite runs the viewer with validation on\n"
                                                                          << r.output;
    const Rgba8Image image = readPng(shot(name));
    ASSERT_EQ(image.width, 320u);
    ASSERT_EQ(image.height, 240u);
    EXPECT_GT(nonBackgroundShare(image), 0.2) << "the presented image is (nearly) blank";
    EXPECT_TRUE(matches(image, offscreen(320, 240), name));
}

// Under Xvfb (no DRI3: lavapipe's swapchain would send each frame through the X socket) on
// lavapipe, a software device, the viewer picks MIT-SHM by itself, and says where the time went.
TEST_F(Viewer, PicksTheShmPathForASoftwareDeviceUnderXvfb) {
    const auto r = view("default_path", "--width 160 --height 120 --frames 12 --print-fps --no-overlay");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(presentedBy(r.output, "shm"));
    EXPECT_NE(r.output.find("software device, X server with MIT-SHM"), std::string::npos) << r.output;
    const size_t fps = r.output.find("obscura-view: fps ");
    ASSERT_NE(fps, std::string::npos) << r.output;
    const std::string line = r.output.substr(fps, r.output.find('\n', fps) - fps);
    EXPECT_NE(line.find("XShmPutImage"), std::string::npos) << "the split names the shm path's parts: " << line;
    EXPECT_NE(line.find("present path: shm ("), std::string::npos) << line;
}

// An X server without MIT-SHM: auto falls back to the swapchain (and still presents the
// picture), a forced shm path is a device failure that names the missing extension.
TEST(ViewerPresentPath, WithoutMitShmAutoUsesTheSwapchainAndShmIsRefused) {
    XvfbDisplay x("", {"-extension", "MIT-SHM"});
    if (!x.running()) GTEST_SKIP() << "no X server for the viewer: " << x.error();
    const std::string viewer = x.environment() + binary("obscura-view") + " " + sourcePath(kScene) +
                               " --width 320 --height 240 --camera 0 --no-overlay --frames 2";
    const std::string shot = outputDir() + "/viewer_no_mit_shm.png";
    const auto fallback = runCommand(viewer + " --screenshot " + shot);
    ASSERT_EQ(fallback.exitCode, 0) << fallback.output;
    EXPECT_TRUE(presentedBy(fallback.output, "swapchain"));
    EXPECT_NE(fallback.output.find("does not offer MIT-SHM"), std::string::npos) << "the reason is given\n" << fallback.output;
    EXPECT_GT(nonBackgroundShare(readPng(shot)), 0.2) << "the swapchain path presented a (nearly) blank image";
    const auto forced = runCommand(viewer + " --present-path shm");
    EXPECT_EQ(forced.exitCode, 3) << forced.output;
    EXPECT_NE(forced.output.find("does not offer MIT-SHM"), std::string::npos) << forced.output;
}

// The background (OBSCURA_environment.background, --background) in the window is obscura-render's:
// the showcase's own (the sky, drawn by the background pipeline in sRGB mode), legacy mode's
// black, the option's colour and the option's environment.
TEST_F(Viewer, ScreenshotShowsTheSameBackgroundAsObscuraRender) {
    struct Case {
        std::string name, options;
        std::array<int, 3> topLeft; // expected where the view shows no geometry; -1: from obscura-render only
    };
    const Case cases[] = {{"background_default", "", {-1, -1, -1}},
                          {"background_legacy", "--color legacy", {0, 0, 0}},
                          {"background_colour", "--color legacy --background 0.2,0.4,0.6,1", {51, 102, 153}},
                          {"background_environment", "--color legacy --background environment", {-1, -1, -1}}};
    Rgba8Image black;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const auto r = view(c.name, "--width 320 --height 240 --camera 0 --no-overlay --frames 2 --screenshot " + shot(c.name) +
                                        " " + c.options);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const Rgba8Image image = readPng(shot(c.name));
        const std::string out = outputDir() + "/viewer_reference_" + c.name + ".png";
        const auto o = runCommand(binary("obscura-render") + " " + sourcePath(kScene) + " --camera 0 --width 320 --height 240 " +
                                  c.options + " -o " + out);
        ASSERT_EQ(o.exitCode, 0) << o.output;
        EXPECT_TRUE(matches(image, readPng(out), c.name));
        if (c.topLeft[0] >= 0) {
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.pixels[size_t(k)], c.topLeft[size_t(k)], 1) << "channel " << k;
        }
        if (c.name == "background_legacy") black = image;
        if (c.name == "background_environment") { // negative control: the sky is not legacy's black
            EXPECT_TRUE(differs(image, black));
        }
    }
}

TEST_P(ViewerOnBothPaths, ResizeDuringTheRunLeavesNoValidationMessage) {
    const std::string script = "frame\nresize 400 300\nframe 2\nresize 160 120\nframe\nresize 200 150\n";
    const std::string name = named("resize");
    const auto r = view(name, "--width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot(name), script);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(presentedBy(r.output, GetParam()));
    EXPECT_NE(r.output.find("validation messages: 0"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("validation "), r.output.find("validation messages: 0")) << "a validation message:\n" << r.output;
    const Rgba8Image image = readPng(shot(name));
    ASSERT_EQ(image.width, 200u) << "the presented image did not follow the window";
    ASSERT_EQ(image.height, 150u);
    // The renderer was rebuilt at the new size and aspect: the same picture as obscura-render's.
    EXPECT_TRUE(matches(image, offscreen(200, 150), name));
}

TEST_F(Viewer, TextureToggleChangesThePictureAndTogglingBackRestoresIt) {
    const Rgba8Image reference = offscreen(320, 240);
    const Rgba8Image off = scripted("toggle_off", "frame\nkey T\n");
    EXPECT_TRUE(differs(off, reference)) << "key T (base colour textures off) did not change the picture";
    const Rgba8Image back = scripted("toggle_back", "key T\nframe\nkey T\n");
    EXPECT_TRUE(matches(back, reference, "toggle_back"));
}

TEST_F(Viewer, LightingKeyStepsThroughTheModesAsObscuraRenderDrawsThem) {
    const Rgba8Image gl = offscreen(320, 240, "--lighting gl");
    const Rgba8Image pbr = offscreen(320, 240, "--lighting pbr");
    const Rgba8Image fragment = offscreen(320, 240);
    // The showcase's plain lit materials are few (most are effects): the modes differ there only.
    EXPECT_FALSE(compareImages(gl, fragment).passed) << "the showcase should look different lit per vertex";
    EXPECT_FALSE(compareImages(pbr, fragment).passed) << "the showcase should look different in pbr";
    EXPECT_TRUE(matches(scripted("lighting_gl", "frame\nkey O\n"), gl, "lighting_gl")) << "key O: fragment -> gl";
    EXPECT_TRUE(matches(scripted("lighting_pbr", "frame\nkey O\nframe\nkey O\n"), pbr, "lighting_pbr"))
        << "key O twice: fragment -> gl -> pbr";
    EXPECT_TRUE(matches(scripted("lighting_back", "frame\nkey O\n", "--lighting pbr"), fragment, "lighting_back"))
        << "key O with --lighting pbr: pbr -> fragment";
}

TEST_F(Viewer, OrbitMovesTheCameraAndTheCameraKeyRestoresIt) {
    const Rgba8Image reference = offscreen(320, 240);
    const Rgba8Image orbited = scripted("orbit", "orbit 40 0\nframe\nzoom 0.8\npan 10 5\n");
    EXPECT_TRUE(differs(orbited, reference)) << "orbit/zoom/pan did not move the camera";
    const Rgba8Image restored = scripted("orbit_restored", "orbit 40 10\nframe\nkey 1\n");
    EXPECT_TRUE(matches(restored, reference, "orbit_restored")) << "key 1 should select the scene's camera 0";
}

// The mouse path through GLFW: X button and motion events sent to the window while the
// viewer waits in its script; the last frame must show the moved camera.
TEST_F(Viewer, MouseDragOrbitsAndTheWheelZooms) {
#ifndef OBSCURA_HAVE_X_SEND_DRAG
    GTEST_SKIP() << "obscura-x-send-drag was not built (libx11-dev missing)";
#endif
    const Rgba8Image reference = offscreen(320, 240);
    for (const std::string& gesture : {std::string("1 100 120 180 120"), std::string("4 160 120 0 0")}) {
        const std::string name = gesture[0] == '1' ? "mouse_drag" : "mouse_wheel";
        const std::string rc = outputDir() + "/viewer_" + name + ".rc", log = outputDir() + "/viewer_" + name + ".log",
                          script = outputDir() + "/viewer_" + name + ".script";
        std::filesystem::remove(rc);
        std::filesystem::remove(shot(name));
        std::ofstream(script) << "frame 2\nsleep 3000\n";
        runCommand("(" + xvfb_->environment() + binary("obscura-view") + " " + sourcePath(kScene) +
                   " --width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot(name) + " --script " + script +
                   " > " + log + " 2>&1; echo $? > " + rc + ") > /dev/null 2>&1 &");
        const auto sent = runCommand(xvfb_->environment() + binary("obscura-x-send-drag") + " " + gesture);
        EXPECT_EQ(sent.exitCode, 0) << sent.output;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!std::filesystem::exists(rc) && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        int exitCode = -1;
        std::ifstream(rc) >> exitCode;
        std::ifstream logFile(log);
        const std::string output((std::istreambuf_iterator<char>(logFile)), std::istreambuf_iterator<char>());
        ASSERT_EQ(exitCode, 0) << output;
        EXPECT_TRUE(differs(readPng(shot(name)), reference)) << name << ": the mouse did not move the camera";
    }
}

TEST_P(ViewerOnBothPaths, HalfRenderScaleIsScaledUpToFillTheWindow) {
    const Rgba8Image image = scripted(named("render_scale"), "frame\n", "--render-scale 0.5");
    ASSERT_EQ(image.width, 320u);
    ASSERT_EQ(image.height, 240u);
    // The method: a 160x120 render blitted up with LINEAR filtering. The same scene rendered
    // at 160x120 by obscura-render and scaled up here by that filter (blits filter sRGB images
    // in linear space: decode, bilinear at the blit's sample points, encode) is the expected
    // picture, by the render tests' metric (its mean of 0.5 covers the 8-bit roundings of the
    // filter's weights and of the sRGB encode, up to 1 level each).
    const Rgba8Image expected = upscaledLinear(offscreen(160, 120), 320, 240);
    EXPECT_TRUE(matches(image, expected, named("render_scale")));
    // Control: the full-resolution picture is not it (the scale reached the renderer).
    EXPECT_FALSE(compareImages(image, offscreen(320, 240)).passed);
}

TEST_F(Viewer, LightKeyTurnsTheFirstLight) {
    // Three presses of L turn the first light by 3 x 15 degrees about +Y: the same scene with the
    // light node rotated so, through obscura-render, is the expected picture; the unturned one
    // must differ.
    const Rgba8Image turned = scripted("light", "key L\nkey L\nkey L\n");
    EXPECT_TRUE(matches(turned, offscreenWithFirstLightTurned(45.0, 320, 240), "light"));
    EXPECT_TRUE(differs(turned, offscreen(320, 240)));
}

TEST_P(ViewerOnBothPaths, OverlayIsDrawnOverThePicture) {
    const std::string name = named("overlay");
    const auto r = view(name, "--width 320 --height 240 --camera 0 --frames 2 --screenshot " + shot(name));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(presentedBy(r.output, GetParam()));
    // The overlay is an ImGui window placed at (8, 8) over the picture: the pixels that differ
    // from obscura-render's must start there and cover a window's worth; every pixel outside
    // their bounding box must be the picture, by the render-test metric.
    const Rgba8Image shotImage = readPng(shot(name)), reference = offscreen(320, 240);
    ASSERT_EQ(shotImage.width, 320u);
    uint32_t x0 = 320, y0 = 240, x1 = 0, y1 = 0;
    for (uint32_t y = 0; y < 240; ++y)
        for (uint32_t x = 0; x < 320; ++x) {
            int d = 0;
            for (int c = 0; c < 3; ++c)
                d = std::max(d, std::abs(int(shotImage.pixels[(size_t(y) * 320 + x) * 4 + c]) -
                                         int(reference.pixels[(size_t(y) * 320 + x) * 4 + c])));
            if (d > 24) x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
        }
    ASSERT_LT(x0, x1) << "the ImGui overlay drew nothing";
    EXPECT_NEAR(x0, 8, 1) << "the overlay window's left edge";
    EXPECT_NEAR(y0, 8, 1) << "the overlay window's top edge";
    EXPECT_GT((x1 - x0) * (y1 - y0), 60u * 30u) << "an overlay of a few lines of text";
    Rgba8Image outside = shotImage;
    for (uint32_t y = y0; y <= y1; ++y)
        for (uint32_t x = x0; x <= x1; ++x)
            std::copy_n(&reference.pixels[(size_t(y) * 320 + x) * 4], 4, &outside.pixels[(size_t(y) * 320 + x) * 4]);
    EXPECT_TRUE(matches(outside, reference, name + "_outside")) << "the overlay changed the picture outside its window";
}

// F1-F8 apply obscura-scene's presets (tools/presets/) to the material under the cursor, picked
// by a ray through the scene; F9 saves. On the Khronos-equivalent sample with a floor and a
// ball: the cursor on the background changes nothing, on the ball F1 makes the ball (only)
// chrome, as obscura-scene apply --material ball draws it.
TEST_F(Viewer, PresetKeyAppliesToTheMaterialUnderTheCursorAndF9SavesTheScene) {
    scene_ = "tests/data/pbr/punctual_lights.gltf";
    const std::string dir = outputDir() + "/viewer_presets";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string saved = dir + "/saved.gltf", name = "preset_chrome";
    // The ball is at the middle of the picture, the background above the floor's far edge.
    const auto r = view(name, "--width 320 --height 240 --camera 0 --no-overlay --screenshot " + shot(name) + " --save " + saved,
                        "frame\ncursor 160 8\nkey F1\nframe\ncursor 160 110\nkey F1\nframe\nkey F9\n");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("no surface under the cursor"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("chrome-sphere on material 1 'ball'"), std::string::npos) << r.output;
    ASSERT_TRUE(std::filesystem::exists(saved)) << r.output;

    const nlohmann::json j = nlohmann::json::parse(std::ifstream(saved));
    EXPECT_EQ(j["materials"][1]["extensions"]["OBSCURA_texgen"]["generated"], "sphereMap") << j["materials"].dump();
    EXPECT_FALSE(j["materials"][0].contains("extensions")) << "the floor was changed too: " << j["materials"][0].dump();
    const std::string modules = std::string(OBSCURA_BUILD_DIR) + "/node_modules";
    ASSERT_TRUE(std::filesystem::exists(modules + "/gltf-validator")) << "tools/run-tests.sh installs npm gltf-validator";
    const auto validated = runCommand("node " + sourcePath("tests/scenes/validate_scenes.js") + " " + modules + " " + dir);
    EXPECT_EQ(validated.exitCode, 0) << validated.output;

    // The same preset by the command line, drawn offscreen, is what the viewer showed.
    const std::string applied = dir + "/applied/scene.gltf", picture = dir + "/applied.png";
    std::filesystem::create_directories(dir + "/applied");
    const auto a = runCommand(binary("obscura-scene") + " apply " + sourcePath(scene_) + " -o " + applied +
                              " --preset chrome-sphere --material ball");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    const auto o = runCommand(binary("obscura-render") + " " + applied + " --camera 0 --width 320 --height 240 -o " + picture);
    ASSERT_EQ(o.exitCode, 0) << o.output;
    const Rgba8Image screenshot = readPng(shot(name));
    EXPECT_TRUE(matches(screenshot, readPng(picture), name));
    const std::string before = dir + "/before.png";
    ASSERT_EQ(
        runCommand(binary("obscura-render") + " " + sourcePath(scene_) + " --camera 0 --width 320 --height 240 -o " + before)
            .exitCode,
        0);
    EXPECT_TRUE(differs(screenshot, readPng(before)));
}

TEST_F(Viewer, EscapeClosesTheWindowAndExitsCleanly) {
    const auto r = view("escape", "--width 160 --height 120 --print-fps --frames 50", "frame\nkey ESCAPE\nframe 50\n");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("not measured (1 frames"), std::string::npos) << "it went on drawing after Escape\n" << r.output;
    EXPECT_NE(r.output.find("validation messages: 0"), std::string::npos) << r.output;
}

TEST_F(Viewer, PrintsTheFrameRate) {
    const auto r = view("fps", "--width 160 --height 120 --frames 12 --print-fps --no-overlay");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("obscura-view: fps "), std::string::npos) << r.output;
}

// A view-dependent map is rebuilt only when the view turns: none a frame while the camera is
// still, at least the showcase's sphere map every frame while it orbits (--print-fps counts them).
TEST_F(Viewer, RebuildsViewDependentMapsOnlyWhenTheViewTurns) {
    auto rebuildsPerFrame = [&](const std::string& name, const std::string& extra) {
        const auto r = view(name, "--width 160 --height 120 --frames 12 --print-fps --no-overlay" + extra);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        const size_t at = r.output.find(" rebuilds a frame");
        const size_t start = at == std::string::npos ? at : r.output.rfind(", ", at);
        if (start == std::string::npos) {
            ADD_FAILURE() << "no rebuild count in the output:\n" << r.output;
            return -1.0;
        }
        return std::stod(r.output.substr(start + 2, at - start - 2));
    };
    EXPECT_EQ(rebuildsPerFrame("maps_still", ""), 0.0) << "a still camera rebuilt a map";
    EXPECT_GE(rebuildsPerFrame("maps_orbit", " --spin 2"), 1.0) << "the sphere map did not follow the orbiting camera";
}

// The screenshot holds the presented pixels (read back from the swapchain image, or the
// MIT-SHM segment the X server was given); this checks that the X server's screen (Xvfb keeps
// it as an XWD file, decoded by its own masks) shows exactly them, and that they are
// obscura-render's picture. The run resizes the window and orbits before the last frame, and
// that frame alone has the scene camera at the new size: a frame presented late (a stale
// one), a segment or swapchain left at the old size or a wrong channel order fails.
class ViewerOnScreen : public ::testing::TestWithParam<std::string> {};

INSTANTIATE_TEST_SUITE_P(PresentPaths, ViewerOnScreen, ::testing::Values("shm", "swapchain"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST_P(ViewerOnScreen, PresentedPixelsReachTheXServer) {
    const std::string name = "viewer_onscreen_" + GetParam();
    const std::string fbdir = outputDir() + "/" + name + "_fb";
    std::filesystem::create_directories(fbdir);
    XvfbDisplay x(fbdir);
    if (!x.running()) GTEST_SKIP() << "no X server for the viewer: " << x.error();
    const std::string shot = outputDir() + "/" + name + ".png", rc = outputDir() + "/" + name + ".rc",
                      script = outputDir() + "/" + name + ".script", log = outputDir() + "/" + name + ".log";
    std::filesystem::remove(shot);
    std::filesystem::remove(rc);
    constexpr uint32_t width = 400, height = 300;
    std::ofstream(script) << "frame 3\nresize " << width << " " << height << "\norbit 30 0\nframe 2\nkey 1\nscreenshot " << shot
                          << "\nframe\nsleep 4000\n";
    runCommand("(" + x.environment() + binary("obscura-view") + " " + sourcePath(kScene) +
               " --width 320 --height 240 --camera 0 --no-overlay --present-path " + GetParam() + " --script " + script + " > " +
               log + " 2>&1; echo $? > " + rc + ") > /dev/null 2>&1 &");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    Rgba8Image presented;
    while (presented.pixels.empty() && std::chrono::steady_clock::now() < deadline && !std::filesystem::exists(rc)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        try {
            if (std::filesystem::exists(shot)) presented = readPng(shot);
        } catch (const std::exception&) { // still being written
        }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500)); // the X server draws what was put
    const Rgba8Image screen = x.screen();
    while (!std::filesystem::exists(rc) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream logFile(log);
    const std::string output((std::istreambuf_iterator<char>(logFile)), std::istreambuf_iterator<char>());
    int exitCode = -1;
    std::ifstream(rc) >> exitCode;
    ASSERT_EQ(exitCode, 0) << output;
    EXPECT_TRUE(presentedBy(output, GetParam()));
    ASSERT_FALSE(presented.pixels.empty()) << output;
    ASSERT_EQ(presented.width, width) << "the presented image did not follow the window";
    ASSERT_EQ(presented.height, height);
    ASSERT_GE(screen.width, width) << "could not read the Xvfb screen from " << fbdir;
    // Without a window manager the window sits at the screen's origin. X keeps no alpha.
    Rgba8Image window{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y)
        std::copy_n(&screen.pixels[size_t(y) * screen.width * 4], width * 4, &window.pixels[size_t(y) * width * 4]);
    for (size_t i = 3; i < presented.pixels.size(); i += 4) presented.pixels[i] = 255;
    EXPECT_GT(nonBackgroundShare(window), 0.2) << "the window on the screen is (nearly) blank";
    const CompareResult c = compareImages(window, presented, CompareTolerance{0.0, 0, 0.0});
    if (!c.passed) writePng(outputDir() + "/" + name + ".screen.png", window);
    EXPECT_TRUE(c.passed) << "the X server shows something else than the presented image: " << c.describe();

    const std::string reference = outputDir() + "/" + name + ".reference.png";
    const auto r = runCommand(binary("obscura-render") + " " + sourcePath(kScene) + " --camera 0 --width " +
                              std::to_string(width) + " --height " + std::to_string(height) + " -o " + reference);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Rgba8Image expected = readPng(reference);
    for (size_t i = 3; i < expected.pixels.size(); i += 4) expected.pixels[i] = 255;
    const CompareResult onScreen = compareImages(window, expected);
    std::cout << "[viewer] " << name << " screen against obscura-render: " << onScreen.describe() << "\n";
    if (!onScreen.passed) writePng(outputDir() + "/" + name + ".screen.png", window);
    EXPECT_TRUE(onScreen.passed) << "the screen does not show the scene camera's picture: " << onScreen.describe();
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
    const auto r =
        runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + binary("obscura-view") + " " + sourcePath(kScene) + " --frames 1");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("DISPLAY"), std::string::npos) << "the message should say what is missing\n" << r.output;
}

} // namespace
} // namespace obscura::test
