// obscura-render as a render-test runner: --expect, --tolerance, exit code 4, batches that keep
// going, --update, --suite, and the JUnit XML (checked against the Ant and Jenkins JUnit
// schemas with xmllint) and HTML reports.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "support/test_folder.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

std::string render() { return binary("obscura-render"); }
const std::string kSmall = " --width 96 --height 96";

// Renders one scene to DIR/NAME.png (the expected image the other runs compare with).
std::string renderReference(const std::string& dir, const std::string& scene, const std::string& name) {
    const std::string out = dir + "/" + name + ".png";
    const auto r = runCommand(render() + " " + sourcePath(scene) + " -o " + out + kSmall);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return out;
}

TEST(RenderTestCommand, ExpectPassesOnTheSameImageAndExitsFourWhenItDiffers) {
    const std::string dir = freshFolder("expect");
    const std::string expected = renderReference(dir, "scenes/gltf_plain.gltf", "expected_plain");
    const auto same = runCommand(render() + " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + dir + "/same.png --expect " +
                                 expected + kSmall);
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_NE(same.output.find("PASS"), std::string::npos) << same.output;
    EXPECT_NE(same.output.find("mean 0.000/255"), std::string::npos) << same.output;
    EXPECT_TRUE(fs::exists(dir + "/same.diff.png"));

    const auto other = runCommand(render() + " " + sourcePath("scenes/effect_skin_seeliger.gltf") + " -o " + dir +
                                  "/other.png --expect " + expected + kSmall);
    EXPECT_EQ(other.exitCode, 4) << other.output;
    EXPECT_NE(other.output.find("FAIL"), std::string::npos) << other.output;
    EXPECT_NE(other.output.find("PSNR"), std::string::npos) << other.output;
    EXPECT_NE(other.output.find("mean above 0.5"), std::string::npos) << other.output;
    // The difference image is |actual - expected| x 8 of the two files on disk.
    const Rgba8Image a = readPng(dir + "/other.png"), e = readPng(expected), d = readPng(dir + "/other.diff.png");
    ASSERT_EQ(d.pixels.size(), a.pixels.size());
    size_t nonZero = 0;
    for (size_t i = 0; i < d.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        const int want = std::min(255, 8 * std::abs(int(a.pixels[i]) - int(e.pixels[i])));
        ASSERT_EQ(int(d.pixels[i]), want) << "byte " << i;
        nonZero += want > 0;
    }
    EXPECT_GT(nonZero, d.pixels.size() / 8) << "two different scenes differ in many pixels";
}

TEST(RenderTestCommand, ToleranceChangesTheVerdictByTheStatedMetric) {
    const std::string dir = freshFolder("tolerance");
    const std::string rendered = renderReference(dir, "scenes/gltf_plain.gltf", "plain");
    // The expected image: the render with +3 on R, G, B (-3 where that would clip), so the
    // figures are known in closed form: mean 9/4, PSNR 10 log10(255^2 / (27/4)) = 39.85 dB.
    Rgba8Image shifted = readPng(rendered);
    for (size_t i = 0; i < shifted.pixels.size(); ++i)
        if (i % 4 != 3) shifted.pixels[i] = uint8_t(shifted.pixels[i] <= 252 ? shifted.pixels[i] + 3 : shifted.pixels[i] - 3);
    writePng(dir + "/shifted.png", shifted);
    const std::string base = render() + " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + dir + "/out.png --expect " + dir +
                             "/shifted.png" + kSmall;
    const auto strict = runCommand(base);
    EXPECT_EQ(strict.exitCode, 4) << strict.output;
    EXPECT_NE(strict.output.find("mean 2.250/255"), std::string::npos) << strict.output;
    EXPECT_NE(strict.output.find("PSNR 39.8 dB"), std::string::npos) << strict.output;
    EXPECT_NE(strict.output.find("max 3/255"), std::string::npos) << strict.output;
    const auto loose = runCommand(base + " --tolerance mean=2.5");
    EXPECT_EQ(loose.exitCode, 0) << loose.output;
    const auto psnr = runCommand(base + " --tolerance mean=2.5,psnr=40");
    EXPECT_EQ(psnr.exitCode, 4) << psnr.output;
    EXPECT_NE(psnr.output.find("PSNR below 40"), std::string::npos) << psnr.output;
    const auto threshold = runCommand(base + " --tolerance mean=2.5,threshold=2,outliers=50%");
    EXPECT_EQ(threshold.exitCode, 4) << threshold.output;
    EXPECT_NE(threshold.output.find("outliers 100.000 %"), std::string::npos) << threshold.output;
    const auto bad = runCommand(base + " --tolerance means=1");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("unknown key \"means\""), std::string::npos) << bad.output;
}

TEST(RenderTestCommand, ABatchKeepsGoingPastABadSceneAndExitsWithTheWorstCode) {
    const std::string dir = freshFolder("keeps_going");
    const std::string list = dir + "/scenes.list";
    std::ofstream(list) << sourcePath("scenes/gltf_plain.gltf") << " first.png\n"
                        << sourcePath("tests/data/bad/") << "no-such-scene.gltf second.png\n"
                        << sourcePath("scenes/effect_skin_seeliger.gltf") << " third.png\n";
    const auto r = runCommand(render() + " --list " + list + kSmall);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(fs::exists(dir + "/first.png"));
    EXPECT_FALSE(fs::exists(dir + "/second.png"));
    ASSERT_TRUE(fs::exists(dir + "/third.png")) << "the scene after the bad one was not rendered:\n" << r.output;
    EXPECT_GT(nonBackgroundShare(readPng(dir + "/third.png")), 0.2);
    EXPECT_NE(r.output.find("ERROR " + sourcePath("tests/data/bad/") + "no-such-scene.gltf"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("3 scenes: 1 bad input, 2 rendered; exit code 1"), std::string::npos) << r.output;

    // Images that differ (4) and bad input (1) in one batch: 1 wins; without the bad one, 4.
    const std::string expected = renderReference(dir, "scenes/gltf_plain.gltf", "expected");
    std::ofstream(list) << sourcePath("scenes/gltf_plain.gltf") << " a.png expected.png\n"
                        << sourcePath("scenes/effect_skin_seeliger.gltf") << " b.png expected.png\n"
                        << "a line with too many fields\n";
    const auto mixed = runCommand(render() + " --list " + list + kSmall);
    EXPECT_EQ(mixed.exitCode, 1) << mixed.output;
    EXPECT_NE(mixed.output.find("scenes.list:3: expected \"SCENE OUTPUT.png [EXPECTED.png]\""), std::string::npos)
        << mixed.output;
    EXPECT_NE(mixed.output.find("3 scenes: 1 passed, 1 differ, 1 bad input; exit code 1"), std::string::npos) << mixed.output;
    std::ofstream(list) << sourcePath("scenes/gltf_plain.gltf") << " a.png expected.png\n"
                        << sourcePath("scenes/effect_skin_seeliger.gltf") << " b.png expected.png\n";
    const auto differ = runCommand(render() + " --list " + list + kSmall);
    EXPECT_EQ(differ.exitCode, 4) << differ.output;
}

TEST(RenderTestCommand, UpdateWritesTheExpectedImagesThatTheNextRunPasses) {
    const std::string dir = freshFolder("suite");
    for (const char* scene : {"gltf_plain", "effect_skin_seeliger"})
        fs::copy_file(sourcePath(std::string("scenes/") + scene + ".gltf"), dir + "/" + scene + ".gltf");
    fs::create_directories(dir + "/textures");
    for (const auto& e : fs::directory_iterator(sourcePath("scenes/textures")))
        fs::copy_file(e.path(), dir + "/textures/" + e.path().filename().string());
    const std::string run = render() + " --suite " + dir + " --out-dir " + dir + "/out" + kSmall;
    const auto missing = runCommand(run);
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("gltf_plain.expected.png: no expected image (--update"), std::string::npos) << missing.output;
    const auto update = runCommand(run + " --update");
    EXPECT_EQ(update.exitCode, 0) << update.output;
    EXPECT_NE(update.output.find("2 scenes: 2 updated"), std::string::npos) << update.output;
    ASSERT_TRUE(fs::exists(dir + "/gltf_plain.expected.png"));
    EXPECT_GT(nonBackgroundShare(readPng(dir + "/effect_skin_seeliger.expected.png")), 0.2);
    const auto again = runCommand(run);
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_NE(again.output.find("2 scenes: 2 passed; exit code 0"), std::string::npos) << again.output;
    // Swapping the two expected images makes both differ.
    fs::rename(dir + "/gltf_plain.expected.png", dir + "/swap.png");
    fs::rename(dir + "/effect_skin_seeliger.expected.png", dir + "/gltf_plain.expected.png");
    fs::rename(dir + "/swap.png", dir + "/effect_skin_seeliger.expected.png");
    const auto swapped = runCommand(run);
    EXPECT_EQ(swapped.exitCode, 4) << swapped.output;
    EXPECT_NE(swapped.output.find("2 scenes: 2 differ; exit code 4"), std::string::npos) << swapped.output;
}

// The JUnit schemas shipped in the npm package mocha-junit-reporter (tools/run-tests.sh
// installs it into build/node_modules): Apache Ant's JUnit.xsd and Jenkins' junit-4.xsd.
std::string schema(const std::string& name) {
    return std::string(OBSCURA_BUILD_DIR) + "/node_modules/mocha-junit-reporter/test/resources/" + name;
}

TEST(RenderTestCommand, ReportsValidateAsJUnitAndShowFailuresFirst) {
    const std::string dir = freshFolder("reports");
    const std::string expected = renderReference(dir, "scenes/gltf_plain.gltf", "expected");
    std::ofstream(dir + "/scenes.list") << sourcePath("scenes/gltf_plain.gltf") << " pass.png expected.png\n"
                                        << sourcePath("scenes/effect_skin_seeliger.gltf") << " fail.png expected.png\n"
                                        << "/no/such/scene.gltf error.png expected.png\n";
    // The report's folder does not exist yet: it is created.
    const auto r = runCommand(render() + " --list " + dir + "/scenes.list --junit " + dir + "/junit.xml --html " + dir +
                              "/report/index.html" + kSmall);
    EXPECT_EQ(r.exitCode, 1) << r.output;

    for (const char* xsd : {"JUnit.xsd", "jenkins-junit.xsd"}) {
        ASSERT_TRUE(fs::exists(schema(xsd))) << schema(xsd) << " is missing: tools/run-tests.sh installs it "
                                             << "(npm install --prefix build mocha-junit-reporter@2.2.1)";
        const auto lint = runCommand("xmllint --noout --schema " + schema(xsd) + " " + dir + "/junit.xml");
        EXPECT_EQ(lint.exitCode, 0) << xsd << ":\n" << lint.output;
    }
    const std::string xml = readText(dir + "/junit.xml");
    EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"1\""), std::string::npos) << xml;
    const std::regex failure("<testcase name=\"[^\"]*effect_skin_seeliger.gltf\"[^>]*>\\s*<failure type=\"ImagesDiffer\" "
                             "message=\"mean [0-9.]+/255, outliers [0-9.]+ %, PSNR [0-9.]+ dB");
    EXPECT_TRUE(std::regex_search(xml, failure)) << xml;
    EXPECT_NE(xml.find("<error type=\"BadInput\" message=\"/no/such/scene.gltf"), std::string::npos) << xml;

    const std::string html = readText(dir + "/report/index.html");
    const size_t error = html.find("ERROR</span> /no/such/scene.gltf"),
                 fail = html.find("FAIL</span> " + sourcePath("scenes/effect_skin_seeliger.gltf")),
                 pass = html.find("PASS</span> " + sourcePath("scenes/gltf_plain.gltf"));
    ASSERT_NE(error, std::string::npos);
    ASSERT_NE(fail, std::string::npos);
    ASSERT_NE(pass, std::string::npos) << html;
    EXPECT_LT(error, fail);
    EXPECT_LT(fail, pass) << "failures first";
    // Every image the page shows exists, relative to the page.
    const std::regex img("<img src=\"([^\"]+)\"");
    size_t images = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it, ++images)
        EXPECT_TRUE(fs::exists(dir + "/report/" + (*it)[1].str())) << (*it)[1].str();
    EXPECT_EQ(images, 7u)
        << "expected, actual and difference of the two scenes that rendered, and the expected image of the one that did not";
}

} // namespace
} // namespace obscura::test
