// A device that fails part-way, through the fault-injection seam of engine/vk/fault_injection.h
// (OBSCURA_INJECT_FAULT): the Nth device-memory allocation fails with out-of-memory, the Nth
// submit or fence wait with VK_ERROR_DEVICE_LOST. At every stage of a render the run ends with
// a clear message and exit 3, no crash, no output and no temporary file; a batch recreates the
// device after the loss and renders its next scene. A missing Vulkan driver is exit 3 too.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path freshFolder(const std::string& name) {
    const fs::path dir = fs::path(outputDir()) / "device_faults" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

int temporaryFilesIn(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir)) n += contains(e.path().filename().string(), ".tmp-");
    return n;
}

// showcase (textures, generated maps, the environment background) at 64x64: every kind of
// allocation and submit a render makes.
std::string renderCommand(const fs::path& png, const std::string& extra = "") {
    return binary("obscura-render") + " " + sourcePath("scenes/showcase.gltf") + " -o " + png.string() +
           " --width 64 --height 64" + extra;
}

struct CallCounts {
    int allocations = 0, submits = 0, waits = 0;
};

CallCounts countCalls(const fs::path& dir) {
    const fs::path stats = dir / "count.json";
    auto r = runCommand(renderCommand(dir / "count.png", " --stats " + stats.string()));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto j = nlohmann::json::parse(std::ifstream(stats));
    CallCounts c;
    c.allocations = j["vulkan_calls"]["allocations"].get<int>();
    c.submits = j["vulkan_calls"]["submits"].get<int>();
    c.waits = j["vulkan_calls"]["waits"].get<int>();
    return c;
}

// Up to `most` call numbers spread over 1..count, the first and last among them.
std::set<int> spread(int count, int most) {
    std::set<int> out;
    for (int i = 0; i < most && count > 0; ++i) out.insert(1 + int(int64_t(i) * (count - 1) / std::max(1, most - 1)));
    return out;
}

void expectCleanDeviceFailure(const fs::path& dir, const std::string& fault, const std::string& result) {
    const fs::path png = dir / "out.png";
    fs::remove(png);
    auto r = runCommand("OBSCURA_INJECT_FAULT=" + fault + " " + renderCommand(png));
    EXPECT_EQ(r.exitCode, 3) << fault << ":\n" << r.output;
    EXPECT_TRUE(contains(r.output, "device error: ")) << fault << ":\n" << r.output;
    EXPECT_TRUE(contains(r.output, result)) << fault << ":\n" << r.output;
    EXPECT_FALSE(contains(r.output, "Validation")) << fault << ":\n" << r.output;
    EXPECT_FALSE(contains(r.output, "Sanitizer")) << fault << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(png)) << fault << ": a partial output";
    EXPECT_EQ(temporaryFilesIn(dir), 0) << fault;
}

TEST(DeviceFaults, OutOfDeviceMemoryAtAnyAllocationEndsTheRenderCleanly) {
    const fs::path dir = freshFolder("allocation");
    const CallCounts counts = countCalls(dir);
    ASSERT_GT(counts.allocations, 5);
    for (int n : spread(counts.allocations, 40))
        expectCleanDeviceFailure(dir, "allocation:" + std::to_string(n), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
}

TEST(DeviceFaults, DeviceLostAtAnySubmitEndsTheRenderCleanly) {
    const fs::path dir = freshFolder("submit");
    const CallCounts counts = countCalls(dir);
    ASSERT_GT(counts.submits, 1);
    for (int n : spread(counts.submits, 40)) expectCleanDeviceFailure(dir, "submit:" + std::to_string(n), "VK_ERROR_DEVICE_LOST");
}

TEST(DeviceFaults, DeviceLostAtAnyFenceWaitEndsTheRenderCleanly) {
    const fs::path dir = freshFolder("wait");
    const CallCounts counts = countCalls(dir);
    ASSERT_GT(counts.waits, 1);
    for (int n : spread(counts.waits, 40)) expectCleanDeviceFailure(dir, "wait:" + std::to_string(n), "VK_ERROR_DEVICE_LOST");
}

// The loss hits the first scene; the batch makes a new device and renders the second.
TEST(DeviceFaults, BatchRecreatesTheDeviceAfterALossAndGoesOn) {
    const fs::path dir = freshFolder("batch");
    for (const std::string fault : {"submit:2", "wait:2", "allocation:3"}) {
        const fs::path first = dir / "first.png", second = dir / "second.png";
        fs::remove(first);
        fs::remove(second);
        const fs::path stats = dir / "batch.json";
        auto r = runCommand("OBSCURA_INJECT_FAULT=" + fault + " " + renderCommand(first) + " " +
                            sourcePath("scenes/showcase.gltf") + " -o " + second.string() + " --stats " + stats.string());
        EXPECT_EQ(r.exitCode, 3) << fault << ":\n" << r.output;
        EXPECT_TRUE(contains(r.output, "2 scenes: 1 device error, 1 rendered; exit code 3")) << fault << ":\n" << r.output;
        EXPECT_FALSE(fs::exists(first)) << fault;
        ASSERT_TRUE(fs::exists(second)) << fault << ":\n" << r.output;
        EXPECT_GT(nonBackgroundShare(readPng(second)), 0.2) << fault;
        EXPECT_EQ(nlohmann::json::parse(std::ifstream(stats))["device_starts"], 2) << fault << ": the device was not made again";
        EXPECT_EQ(temporaryFilesIn(dir), 0) << fault;
    }
}

TEST(DeviceFaults, MissingVulkanDriverIsAClearDeviceError) {
    const fs::path dir = freshFolder("no_driver");
    auto r = runCommand("VK_ICD_FILENAMES=" + (dir / "no-such-icd.json").string() + " " + renderCommand(dir / "out.png"));
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_TRUE(contains(r.output, "no Vulkan driver could be loaded")) << r.output;
    EXPECT_TRUE(contains(r.output, "no-such-icd.json")) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    // A manifest that names a library that is not there.
    std::ofstream(dir / "broken.json") << R"({"file_format_version": "1.0.0", "ICD": {"library_path": ")"
                                       << (dir / "libno_such_driver.so").string() << R"(", "api_version": "1.3.0"}})";
    auto broken = runCommand("VK_ICD_FILENAMES=" + (dir / "broken.json").string() + " " + renderCommand(dir / "out.png"));
    EXPECT_EQ(broken.exitCode, 3) << broken.output;
    EXPECT_TRUE(contains(broken.output, "no Vulkan driver could be loaded")) << broken.output;
}

} // namespace
} // namespace obscura::test
