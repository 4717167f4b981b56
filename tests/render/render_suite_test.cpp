// obscura-render --suite with a manifest (obscura-suite.json): recursive suites named by relative
// paths, per-scene settings that change the render, skip and known-failure marks, --list-tests
// and --only (what the CMake function that registers one ctest test per scene uses).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "support/test_folder.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

std::string render() { return binary("obscura-render"); }

// DIR/a/box.gltf and DIR/b/box.gltf (two different scenes of one file name) and DIR/top.gltf,
// scenes that read no outside file.
std::string makeSuite(const std::string& name, const std::string& manifest) {
    const std::string dir = freshFolder(name);
    fs::create_directories(dir + "/suite/a");
    fs::create_directories(dir + "/suite/b");
    fs::copy_file(sourcePath("scenes/effect_skin_seeliger.gltf"), dir + "/suite/a/box.gltf");
    fs::copy_file(sourcePath("scenes/effect_phong_map.gltf"), dir + "/suite/b/box.gltf");
    fs::copy_file(sourcePath("scenes/texgen_object_linear_contours.gltf"), dir + "/suite/top.gltf");
    if (!manifest.empty()) std::ofstream(dir + "/suite/obscura-suite.json") << manifest;
    return dir;
}

std::string suiteRun(const std::string& dir) { return render() + " --suite " + dir + "/suite --out-dir " + dir + "/out"; }

const char* kSmallSuite = R"({"name": "small", "defaults": {"width": 40, "height": 30, "labels": ["fast"]}})";

TEST(RenderSuite, NamesAreRelativePathsAndTwoScenesOfOneFileNameDoNotCollide) {
    const std::string dir = makeSuite("suite_names", kSmallSuite);
    const auto update = runCommand(suiteRun(dir) + " --update");
    ASSERT_EQ(update.exitCode, 0) << update.output;
    for (const char* name : {"a/box", "b/box"}) {
        EXPECT_TRUE(fs::exists(dir + "/suite/" + name + ".expected.png")) << name;
        EXPECT_TRUE(fs::exists(dir + "/out/" + name + ".png")) << name;
    }
    EXPECT_NE(update.output.find("UPDATED a/box.gltf"), std::string::npos) << update.output;
    EXPECT_NE(update.output.find("UPDATED b/box.gltf"), std::string::npos) << update.output;
    const auto pass = runCommand(suiteRun(dir) + " --junit " + dir + "/junit.xml");
    EXPECT_EQ(pass.exitCode, 0) << pass.output;
    EXPECT_NE(pass.output.find("3 scenes: 3 passed"), std::string::npos) << pass.output;
    const std::string xml = readText(dir + "/junit.xml");
    EXPECT_NE(xml.find("<testsuite name=\"small\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testcase name=\"a/box.gltf\" classname=\"small.a\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("<testcase name=\"top.gltf\" classname=\"small\""), std::string::npos) << xml;
    // Each compares with its own expected image: swapped, both differ.
    fs::rename(dir + "/suite/a/box.expected.png", dir + "/swap.png");
    fs::rename(dir + "/suite/b/box.expected.png", dir + "/suite/a/box.expected.png");
    fs::rename(dir + "/swap.png", dir + "/suite/b/box.expected.png");
    const auto swapped = runCommand(suiteRun(dir));
    EXPECT_EQ(swapped.exitCode, 4) << swapped.output;
    EXPECT_NE(swapped.output.find("3 scenes: 1 passed, 2 differ"), std::string::npos) << swapped.output;
}

TEST(RenderSuite, ListTestsPrintsTheTestsWithTheirLabelsAndMarks) {
    const std::string dir = makeSuite("suite_list", R"({"defaults": {"labels": ["fast"]}, "scenes": {
        "b/box.gltf": {"skip": "waits for the new lighting", "labels": ["lighting"]},
        "top.gltf": {"knownFailure": "contours alias"}}})");
    const auto r = runCommand(render() + " --suite " + dir + "/suite --list-tests 2>/dev/null");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json list = nlohmann::json::parse(r.output);
    EXPECT_EQ(list["suite"], "suite") << "the folder's name when the manifest gives none";
    ASSERT_EQ(list["tests"].size(), 3u) << r.output;
    EXPECT_EQ(list["tests"][0]["name"], "a/box.gltf");
    EXPECT_EQ(list["tests"][1]["name"], "b/box.gltf");
    EXPECT_EQ(list["tests"][2]["name"], "top.gltf");
    EXPECT_EQ(list["tests"][0]["labels"], nlohmann::json({"fast"}));
    EXPECT_EQ(list["tests"][1]["labels"], nlohmann::json({"fast", "lighting"}));
    EXPECT_TRUE(list["tests"][0]["skip"].is_null());
    EXPECT_EQ(list["tests"][1]["skip"], "waits for the new lighting");
    EXPECT_EQ(list["tests"][2]["knownFailure"], "contours alias");
    const auto named = runCommand(render() + " --suite " + dir + "/suite --list-tests --suite-name nightly 2>/dev/null");
    EXPECT_EQ(nlohmann::json::parse(named.output)["suite"], "nightly");
}

TEST(RenderSuite, ManifestSettingsChangeTheRenderOfEachScene) {
    const std::string dir = makeSuite("suite_settings", R"({"defaults": {"width": 40, "height": 30},
        "scenes": {"a/box.gltf": {"width": 24, "height": 20}, "top.gltf": {"color": "legacy"}}})");
    const auto update = runCommand(suiteRun(dir) + " --update");
    ASSERT_EQ(update.exitCode, 0) << update.output;
    const Rgba8Image a = readPng(dir + "/suite/a/box.expected.png"), b = readPng(dir + "/suite/b/box.expected.png");
    EXPECT_EQ(a.width, 24u);
    EXPECT_EQ(a.height, 20u);
    EXPECT_EQ(b.width, 40u);
    EXPECT_EQ(b.height, 30u);
    // The manifest wins over the command line: --width 64 changes nothing, so every scene passes.
    const auto wider = runCommand(suiteRun(dir) + " --width 64 --height 64");
    EXPECT_EQ(wider.exitCode, 0) << wider.output;
    // The colour mode: the same scene in srgb differs from its legacy expected image.
    const auto srgb = runCommand(render() + " " + dir + "/suite/top.gltf -o " + dir + "/top-srgb.png --expect " + dir +
                                 "/suite/top.expected.png --width 40 --height 30 --color srgb");
    EXPECT_EQ(srgb.exitCode, 4) << "the manifest's legacy colour made top.expected.png:\n" << srgb.output;
}

// The expected image of b/box.gltf with +3 on R, G and B: mean difference 2.25 (the metric's).
void shiftExpectedImage(const std::string& file) {
    Rgba8Image image = readPng(file);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (i % 4 != 3) image.pixels[i] = uint8_t(image.pixels[i] <= 252 ? image.pixels[i] + 3 : image.pixels[i] - 3);
    writePng(file, image);
}

TEST(RenderSuite, ASceneToleranceSkipAndKnownFailureChangeItsVerdict) {
    const std::string dir = makeSuite("suite_marks", kSmallSuite);
    ASSERT_EQ(runCommand(suiteRun(dir) + " --update").exitCode, 0);
    shiftExpectedImage(dir + "/suite/b/box.expected.png");
    fs::rename(dir + "/suite/a/box.expected.png", dir + "/a-box.png");
    fs::copy_file(dir + "/suite/top.expected.png", dir + "/suite/a/box.expected.png"); // a/box.gltf now differs
    const auto unmarked = runCommand(suiteRun(dir));
    EXPECT_EQ(unmarked.exitCode, 4) << unmarked.output;
    EXPECT_NE(unmarked.output.find("FAIL b/box.gltf: mean 2.250/255"), std::string::npos) << unmarked.output;

    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"defaults": {"width": 40, "height": 30},
        "scenes": {"b/box.gltf": {"tolerance": "mean=2.5"}, "a/box.gltf": {"knownFailure": "the contours golden"}}})";
    const auto marked = runCommand(suiteRun(dir));
    EXPECT_EQ(marked.exitCode, 0) << marked.output;
    EXPECT_NE(marked.output.find("PASS b/box.gltf: mean 2.250/255"), std::string::npos) << marked.output;
    EXPECT_NE(marked.output.find("XFAIL a/box.gltf: known failure (the contours golden)"), std::string::npos) << marked.output;
    EXPECT_NE(marked.output.find("3 scenes: 2 passed, 1 known failure; exit code 0"), std::string::npos) << marked.output;

    fs::remove(dir + "/suite/a/box.expected.png");
    fs::remove_all(dir + "/out");
    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"defaults": {"width": 40, "height": 30},
        "scenes": {"a/box.gltf": {"skip": "no expected image yet"}, "b/box.gltf": {"tolerance": "mean=2.5"}}})";
    const auto skipped = runCommand(suiteRun(dir) + " --only a/box.gltf");
    EXPECT_EQ(skipped.exitCode, 0) << skipped.output;
    EXPECT_NE(skipped.output.find("\nSKIP a/box.gltf: no expected image yet"), std::string::npos) << skipped.output;
    EXPECT_FALSE(fs::exists(dir + "/out/a/box.png")) << "a skipped scene is not rendered";
}

TEST(RenderSuite, OnlyRunsTheNamedTestsAndRefusesAnUnknownName) {
    const std::string dir = makeSuite("suite_only", kSmallSuite);
    const auto one = runCommand(suiteRun(dir) + " --update --only b/box.gltf");
    EXPECT_EQ(one.exitCode, 0) << one.output;
    EXPECT_NE(one.output.find("1 scene: 1 updated"), std::string::npos) << one.output;
    EXPECT_TRUE(fs::exists(dir + "/suite/b/box.expected.png"));
    EXPECT_FALSE(fs::exists(dir + "/suite/a/box.expected.png"));
    const auto unknown = runCommand(suiteRun(dir) + " --only box.gltf");
    EXPECT_EQ(unknown.exitCode, 1) << unknown.output;
    EXPECT_NE(unknown.output.find("--only box.gltf: no such test in the suite"), std::string::npos) << unknown.output;
}

TEST(RenderSuite, ABadManifestIsBadInputNamingTheField) {
    const std::string dir = makeSuite("suite_bad", R"({"defaults": {"widht": 40}})");
    const auto typo = runCommand(suiteRun(dir));
    EXPECT_EQ(typo.exitCode, 1) << typo.output;
    EXPECT_NE(typo.output.find("obscura-suite.json does not follow its schema"), std::string::npos) << typo.output;
    EXPECT_NE(typo.output.find("widht"), std::string::npos) << typo.output;
    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"scenes": {"c/box.gltf": {"width": 8}}})";
    const auto missing = runCommand(suiteRun(dir) + " --list-tests");
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("/scenes/c/box.gltf names no scene of the suite"), std::string::npos) << missing.output;
    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"scenes": {"top.gltf": {"tolerance": "mean=x"}}})";
    const auto tolerance = runCommand(suiteRun(dir) + " --list-tests");
    EXPECT_EQ(tolerance.exitCode, 1) << tolerance.output;
    EXPECT_NE(tolerance.output.find("/scenes/top.gltf"), std::string::npos) << tolerance.output;
}

std::string textOf(const PngText& text, const std::string& keyword) {
    for (const auto& [key, value] : text)
        if (key == keyword) return value;
    return "(none)";
}

TEST(RenderSuite, ExpectedImagesRecordHowTheyWereMadeAndAnotherSettingWarnsNamingIt) {
    const std::string dir = makeSuite("suite_provenance", kSmallSuite);
    ASSERT_EQ(runCommand(suiteRun(dir) + " --update --only top.gltf").exitCode, 0);
    const PngText text = readPngText(dir + "/suite/top.expected.png");
    EXPECT_EQ(textOf(text, "Obscura width"), "40");
    EXPECT_EQ(textOf(text, "Obscura height"), "30");
    EXPECT_EQ(textOf(text, "Obscura color"), "srgb");
    EXPECT_EQ(textOf(text, "Obscura tone map"), "none");
    EXPECT_NE(textOf(text, "Obscura device").find("llvmpipe"), std::string::npos)
        << "render tests use lavapipe unless a device is named: " << textOf(text, "Obscura device");
    EXPECT_NE(textOf(text, "Obscura driver").find("Mesa"), std::string::npos) << textOf(text, "Obscura driver");
    const auto version = runCommand(render() + " --version");
    EXPECT_NE(version.output.find("obscura-render " + textOf(text, "Obscura version")), std::string::npos) << version.output;
    EXPECT_NE(version.output.find("git revision: " + textOf(text, "Obscura git revision")), std::string::npos) << version.output;

    const auto same = runCommand(suiteRun(dir) + " --only top.gltf");
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_EQ(same.output.find("warning"), std::string::npos) << same.output;
    // Another tone map: the comparison fails or passes by the metric alone, and the line says
    // which setting differs from the one that made the expected image.
    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"defaults": {"width": 40, "height": 30,
        "toneMap": "khr-pbr-neutral", "tolerance": "mean=255,outliers=100%"}})";
    const auto other = runCommand(suiteRun(dir) + " --only top.gltf --results " + dir + "/results.json");
    EXPECT_EQ(other.exitCode, 0) << other.output;
    EXPECT_NE(other.output.find("warning: the expected image was made with other settings or on another device: tone map "
                                "khr-pbr-neutral here, none in the expected image"),
              std::string::npos)
        << other.output;
    EXPECT_EQ(other.output.find("width"), std::string::npos) << "only what differs is named:\n" << other.output;
    const nlohmann::json results = nlohmann::json::parse(readText(dir + "/results.json"));
    EXPECT_NE(results["tests"][0]["warning"].get<std::string>().find("tone map"), std::string::npos) << results.dump(2);
}

std::string bytesOf(const std::string& file) { return readText(file); }

TEST(RenderSuite, UpdateMissingWritesOnlyMissingImagesAndChangedOnlyThoseThatDiffer) {
    const std::string dir = makeSuite("suite_update_modes", kSmallSuite);
    ASSERT_EQ(runCommand(suiteRun(dir) + " --update").exitCode, 0);
    const std::string aFile = dir + "/suite/a/box.expected.png", bFile = dir + "/suite/b/box.expected.png",
                      topFile = dir + "/suite/top.expected.png";
    // a/box.gltf: missing; b/box.gltf: differs (top's image); top.gltf: passes.
    fs::remove(aFile);
    fs::copy_file(topFile, bFile, fs::copy_options::overwrite_existing);
    const std::string topBefore = bytesOf(topFile);

    const auto missing = runCommand(suiteRun(dir) + " --update=missing");
    EXPECT_EQ(missing.exitCode, 4) << "b/box.gltf still differs:\n" << missing.output;
    EXPECT_TRUE(fs::exists(aFile));
    EXPECT_EQ(bytesOf(bFile), bytesOf(topFile)) << "--update=missing rewrote an existing expected image";
    EXPECT_NE(missing.output.find("UPDATED a/box.gltf: wrote " + aFile + " (new)"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("FAIL b/box.gltf"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("--update=missing wrote 1 expected image (1 new, 0 changed, 0 the same); 2 compared and "
                                  "left as they were"),
              std::string::npos)
        << missing.output;

    const std::string aBefore = bytesOf(aFile);
    const auto changed = runCommand(suiteRun(dir) + " --update=changed");
    EXPECT_EQ(changed.exitCode, 0) << changed.output;
    EXPECT_NE(bytesOf(bFile), bytesOf(topFile)) << "--update=changed left the differing image";
    EXPECT_EQ(bytesOf(topFile), topBefore);
    EXPECT_EQ(bytesOf(aFile), aBefore);
    EXPECT_NE(changed.output.find("--update=changed wrote 1 expected image (0 new, 1 changed, 0 the same); 2 compared and "
                                  "left as they were"),
              std::string::npos)
        << changed.output;
    const auto again = runCommand(suiteRun(dir));
    EXPECT_EQ(again.exitCode, 0) << again.output;
    const auto badMode = runCommand(suiteRun(dir) + " --update=some");
    EXPECT_EQ(badMode.exitCode, 2) << badMode.output;
}

} // namespace
} // namespace obscura::test
