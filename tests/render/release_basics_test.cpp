// The basics of a released tool: every program answers --version with its version (CMake's
// project version), the git revision it was built from and the Vulkan device and driver it
// would use; the LICENSE file is MIT and the README names it; a batch prints its progress as
// "[i/N elapsed]".
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The revision printed is one of this checkout's commits (or "unknown" outside a git checkout).
void expectKnownRevision(const std::string& output, const std::string& program) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(output, m, std::regex("\ngit revision: ([0-9a-zA-Z.-]+)\n"))) << output;
    std::string revision = m[1].str();
    if (revision == "unknown") return;
    const size_t dirty = revision.find("-dirty");
    if (dirty != std::string::npos) revision.resize(dirty);
    const size_t g = revision.rfind("-g"); // describe's TAG-N-gHASH form
    if (g != std::string::npos) revision = revision.substr(g + 2);
    auto r = runCommand("git -C " + sourcePath("") + " rev-parse --verify --quiet " + revision + "^{commit}");
    EXPECT_EQ(r.exitCode, 0) << program << ": revision " << revision << " is not a commit of this checkout";
}

void expectVersion(const std::string& program, bool vulkan = true) {
    const std::string path = binary(program);
    if (!fs::exists(path)) GTEST_SKIP() << path << " is not built";
    auto r = runCommand(path + " --version");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("^" + program + " [0-9]+\\.[0-9]+(\\.[0-9]+)?\n"))) << r.output;
    expectKnownRevision(r.output, program);
    if (vulkan) {
        // The suite pins lavapipe (support/test_main.cpp).
        EXPECT_TRUE(std::regex_search(r.output, std::regex("\nVulkan device: llvmpipe[^\n]*\n"))) << r.output;
        EXPECT_TRUE(std::regex_search(r.output, std::regex("\nVulkan driver: llvmpipe \\(Mesa [0-9][^\n]*\\), driver version "
                                                           "[0-9]+\\.[0-9]+\\.[0-9]+ \\([0-9]+\\), Vulkan 1\\.[0-9]+\\.[0-9]+")))
            << r.output;
    }
}

TEST(ReleaseBasics, RenderPrintsItsVersionRevisionAndDevice) { expectVersion("obscura-render"); }
TEST(ReleaseBasics, ViewPrintsItsVersionRevisionAndDevice) { expectVersion("obscura-view"); }
TEST(ReleaseBasics, BenchPrintsItsVersionRevisionAndDevice) { expectVersion("obscura-bench"); }
TEST(ReleaseBasics, BenchFloorPrintsItsVersionRevisionAndDevice) { expectVersion("obscura-bench-floor"); }
TEST(ReleaseBasics, GlPicturePrintsItsVersionAndRevision) { expectVersion("obscura-gl-picture", false); }
TEST(ReleaseBasics, ScenePrintsItsVersionAndRevision) { expectVersion("obscura-scene", false); }

TEST(ReleaseBasics, VersionWithoutADriverSaysSoAndStillExitsZero) {
    auto r = runCommand("VK_ICD_FILENAMES=/nonexistent/icd.json " + binary("obscura-render") + " --version");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("\nVulkan device: none \\(no Vulkan driver could be loaded"))) << r.output;
}

TEST(ReleaseBasics, LicenseIsMitAndTheReadmeNamesIt) {
    const std::string license = readText(sourcePath("LICENSE"));
    EXPECT_EQ(license.rfind("MIT License\n", 0), 0u) << license.substr(0, 80);
    EXPECT_NE(license.find("Copyright (c) 2026 The Obscura authors"), std::string::npos);
    EXPECT_NE(license.find("THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND"), std::string::npos);
    EXPECT_NE(readText(sourcePath("README.md")).find("[LICENSE](LICENSE)"), std::string::npos);
}

TEST(ReleaseBasics, BatchProgressIsCountAndElapsedTime) {
    const fs::path dir = fs::path(outputDir()) / "release_progress";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string cmd = binary("obscura-render");
    for (int i = 0; i < 3; ++i)
        cmd += " " + sourcePath("scenes/gltf_plain.gltf") + " -o " + (dir / ("p" + std::to_string(i) + ".png")).string();
    cmd += " " + sourcePath("tests/data/bad/no-such-scene.gltf") + " -o " + (dir / "bad.png").string();
    auto r = runCommand(cmd + " --width 48 --height 48");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const std::regex line("obscura-render: \\[([0-9]+)/4 ([0-9]+\\.[0-9])s\\] (OK|ERROR) ");
    int expected = 1;
    double last = 0;
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), line); it != std::sregex_iterator(); ++it) {
        EXPECT_EQ(std::stoi((*it)[1].str()), expected++) << r.output;
        const double elapsed = std::stod((*it)[2].str());
        EXPECT_GE(elapsed, last) << r.output;
        last = elapsed;
    }
    EXPECT_EQ(expected, 5) << "one [i/4] line per scene:\n" << r.output;
    EXPECT_NE(r.output.find("obscura-render: 4 scenes: 1 bad input, 3 rendered; exit code 1"), std::string::npos) << r.output;
}

} // namespace
} // namespace obscura::test
