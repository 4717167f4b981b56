// main() of every test binary: pins the suite's environment (lavapipe ICD, validation on,
// private caches and output folder), then runs GoogleTest. Variables already set win, so a
// developer can point a run at another device or cache.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    const std::string build = OBSCURA_BUILD_DIR;
    const std::pair<const char*, std::string> defaults[] = {
        {"VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"},
        {"OBSCURA_VALIDATION", "1"},
        {"XDG_RUNTIME_DIR", build + "/xdg-runtime"},
        {"OBSCURA_CACHE_DIR", build + "/test-cache/obscura"},
        {"MESA_SHADER_CACHE_DIR", build + "/test-cache/mesa"},
        {"OBSCURA_TEST_OUTPUT", build + "/test-output"},
        {"OBSCURA_BIN_DIR", build + "/bin"},
    };
    for (const auto& [name, value] : defaults) setenv(name, value.c_str(), 0);
    std::filesystem::create_directories(build + "/xdg-runtime");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
