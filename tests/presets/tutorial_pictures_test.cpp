// docs/tutorial.md's pictures are what its commands render today: tools/dev/make-tutorial.sh
// (the commands, checked against the tutorial's text by check_tutorial.py) renders them again
// into the test output, and each is compared with the committed one by the render tests' metric.
#include <filesystem>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

TEST(PresetDocs, TutorialPicturesAreWhatItsCommandsRender) {
    const std::filesystem::path out = outputDir() + "/tutorial";
    std::filesystem::remove_all(out);
    const auto r = runCommand("OBSCURA_BUILD_DIR=" + std::string(OBSCURA_BUILD_DIR) + " bash " +
                              sourcePath("tools/dev/make-tutorial.sh") + " " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    int compared = 0;
    for (const auto& committed : std::filesystem::directory_iterator(sourcePath("docs/tutorial"))) {
        if (committed.path().extension() != ".png") continue;
        const std::filesystem::path fresh = out / committed.path().filename();
        ASSERT_TRUE(std::filesystem::exists(fresh)) << committed.path() << ": the script no longer makes it";
        const CompareResult c = compareImages(readPng(fresh), readPng(committed.path()));
        EXPECT_TRUE(c.passed) << committed.path() << " is not what its command renders now: " << c.explain({})
                              << " (bash tools/dev/make-tutorial.sh remakes the pictures; look at each)";
        ++compared;
    }
    EXPECT_GE(compared, 9) << "docs/tutorial/ has fewer pictures than the tutorial's nine";
}

} // namespace
} // namespace obscura::test
