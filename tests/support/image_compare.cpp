#include "support/image_compare.h"

#include <cstdlib>
#include <filesystem>

namespace obscura::test {

std::string outputDir() {
    const char* dir = std::getenv("OBSCURA_TEST_OUTPUT");
    std::string out = dir ? dir : (std::string(OBSCURA_BUILD_DIR) + "/test-output");
    std::filesystem::create_directories(out);
    return out;
}

std::string sourcePath(const std::string& relative) { return std::string(OBSCURA_SOURCE_DIR) + "/" + relative; }

::testing::AssertionResult matchesGolden(const std::string& name, const Rgba8Image& actual, const CompareTolerance& tol) {
    if (nonBackgroundShare(actual) < 0.01)
        return ::testing::AssertionFailure() << name << ": the rendered image is (almost) one flat colour";
    const std::string golden = sourcePath("tests/golden/" + name + ".png");
    const char* update = std::getenv("OBSCURA_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        writePng(golden, actual);
        return ::testing::AssertionSuccess() << "golden " << golden << " regenerated";
    }
    if (!std::filesystem::exists(golden)) {
        writePng(outputDir() + "/" + name + ".actual.png", actual);
        return ::testing::AssertionFailure()
               << "no golden " << golden << " (OBSCURA_UPDATE_GOLDENS=1 creates it; review it by eye)";
    }
    const Rgba8Image expected = readPng(golden);
    const CompareResult r = compareImages(actual, expected, tol);
    if (r.passed) return ::testing::AssertionSuccess() << name << ": " << r.describe();
    const std::string base = outputDir() + "/" + name;
    writePng(base + ".actual.png", actual);
    writePng(base + ".diff.png", diffImage(actual, expected));
    return ::testing::AssertionFailure() << name << " differs from its golden: " << r.explain(tol)
                                         << " (tolerance: " << tol.describe() << "); wrote " << base
                                         << ".actual.png and .diff.png";
}

} // namespace obscura::test
