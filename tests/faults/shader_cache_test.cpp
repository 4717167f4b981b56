// The shader cache cannot poison runs: a damaged entry (bytes changed, cut short at a multiple
// of 4, another key's content) is a miss, compiled again and replaced with one warning, and
// the image is the one an empty cache gives; the folder stays within its size bound by
// removing the least recently used entries; processes sharing it stay correct; a cache folder
// (or a HOME) that cannot be written leaves rendering working, with a warning.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "vk/shader_cache.h"

namespace obscura::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path freshFolder(const std::string& name) {
    const fs::path dir = fs::path(outputDir()) / "shader_cache" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<fs::path> entriesIn(const fs::path& cache) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(cache, ec))
        if (e.path().extension() == ".spvc") out.push_back(e.path());
    return out;
}

std::vector<uint8_t> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& file, const std::vector<uint8_t>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

struct CacheRun {
    CommandResult result;
    nlohmann::json stats;
    Rgba8Image image;
};

// One showcase render at 96x96 with `cache` as the shader cache.
CacheRun renderWithCache(const fs::path& cache, const fs::path& dir, const std::string& name, const std::string& env = "") {
    const fs::path png = dir / (name + ".png"), stats = dir / (name + ".json");
    CacheRun run;
    run.result = runCommand(env + " OBSCURA_CACHE_DIR=" + cache.string() + " " + binary("obscura-render") + " " +
                            sourcePath("scenes/showcase.gltf") + " -o " + png.string() + " --width 96 --height 96 --stats " +
                            stats.string());
    if (run.result.exitCode == 0) {
        run.stats = nlohmann::json::parse(std::ifstream(stats));
        run.image = readPng(png);
    }
    return run;
}

// Every entry damaged by `damage`, then a run: a miss per entry (compiled again, one warning),
// the same pixels as the clean run, and a third run served from the replaced entries.
void expectDamageIsAMiss(const std::string& name, const std::function<void(std::vector<uint8_t>&)>& damage) {
    const fs::path dir = freshFolder(name), cache = dir / "cache";
    const CacheRun clean = renderWithCache(cache, dir, "clean");
    ASSERT_EQ(clean.result.exitCode, 0) << clean.result.output;
    const int compiled = clean.stats["shaders"]["compiled"].get<int>();
    ASSERT_GT(compiled, 0);
    const auto entries = entriesIn(cache);
    ASSERT_EQ(int(entries.size()), compiled);
    for (const auto& e : entries) {
        std::vector<uint8_t> bytes = readBytes(e);
        damage(bytes);
        writeBytes(e, bytes);
    }
    const CacheRun damaged = renderWithCache(cache, dir, "damaged");
    ASSERT_EQ(damaged.result.exitCode, 0) << damaged.result.output;
    EXPECT_EQ(damaged.stats["shaders"]["compiled"].get<int>(), compiled);
    EXPECT_EQ(damaged.stats["shaders"]["damaged"].get<int>(), compiled);
    EXPECT_EQ(damaged.stats["shaders"]["cached"].get<int>(), 0);
    size_t warnings = 0;
    for (size_t at = 0; (at = damaged.result.output.find("is damaged", at)) != std::string::npos; ++at) ++warnings;
    EXPECT_EQ(warnings, 1u) << damaged.result.output;
    EXPECT_TRUE(damaged.image.pixels == clean.image.pixels) << "a damaged entry changed the image";
    const CacheRun replaced = renderWithCache(cache, dir, "replaced");
    ASSERT_EQ(replaced.result.exitCode, 0) << replaced.result.output;
    EXPECT_EQ(replaced.stats["shaders"]["cached"].get<int>(), compiled);
    EXPECT_FALSE(contains(replaced.result.output, "damaged")) << replaced.result.output;
}

// A byte of the SPIR-V changed, well past its header: the old cache (magic number and size
// only) handed it to the driver, which failed with VK_ERROR_UNKNOWN or drew something else.
TEST(ShaderCache, ChangedBytesAreAMissRebuiltWithOneWarning) {
    expectDamageIsAMiss("changed", [](std::vector<uint8_t>& bytes) {
        bytes[bytes.size() * 3 / 4] ^= 0x5a;
        bytes[bytes.size() - 7] ^= 0x01;
    });
}

TEST(ShaderCache, EntriesCutShortAtAMultipleOfFourAreAMiss) {
    expectDamageIsAMiss("truncated", [](std::vector<uint8_t>& bytes) { bytes.resize((bytes.size() / 2) & ~size_t(3)); });
}

TEST(ShaderCache, EveryChangedByteAndEveryCutOfAnEntryIsRefused) {
    const std::string key = "glslang test; mesh.frag|1|A B=2";
    const std::vector<uint32_t> spirv = {0x07230203u, 0x00010600u, 8, 42, 0, 0x00020011u, 1, 0xdeadbeefu};
    const std::vector<uint8_t> entry = ShaderCache::encodeEntry(key, spirv);
    std::string why;
    ASSERT_TRUE(ShaderCache::decodeEntry(entry, key, why).has_value()) << why;
    EXPECT_TRUE(*ShaderCache::decodeEntry(entry, key, why) == spirv);
    for (size_t i = 0; i < entry.size(); ++i) {
        std::vector<uint8_t> bad = entry;
        bad[i] ^= 0x10;
        EXPECT_FALSE(ShaderCache::decodeEntry(bad, key, why).has_value()) << "byte " << i << " changed";
    }
    for (size_t n = 0; n < entry.size(); n += 4)
        EXPECT_FALSE(ShaderCache::decodeEntry(std::vector<uint8_t>(entry.begin(), entry.begin() + long(n)), key, why))
            << "cut at " << n;
    EXPECT_FALSE(ShaderCache::decodeEntry(entry, key + " C", why).has_value()) << "another key's entry";
}

TEST(ShaderCache, FolderStaysWithinItsBoundRemovingTheLeastRecentlyUsed) {
    const fs::path dir = freshFolder("bound");
    const std::vector<uint32_t> spirv(1024, 0x07230203u); // 4 KiB of SPIR-V an entry
    const uint64_t entryBytes = ShaderCache::encodeEntry("k0", spirv).size();
    ShaderCache cache(dir, entryBytes * 3);
    const auto now = fs::file_time_type::clock::now();
    for (int i = 0; i < 3; ++i) {
        cache.store("k" + std::to_string(i), spirv);
        fs::last_write_time(cache.entryPath("k" + std::to_string(i)), now - std::chrono::minutes(10 - i));
    }
    ASSERT_TRUE(cache.load("k0").has_value()); // k0 used last: k1 is now the least recently used
    cache.store("k3", spirv);
    EXPECT_EQ(cache.stats().evicted, 1u);
    EXPECT_TRUE(fs::exists(cache.entryPath("k0")));
    EXPECT_FALSE(fs::exists(cache.entryPath("k1")));
    EXPECT_TRUE(fs::exists(cache.entryPath("k2")));
    EXPECT_TRUE(fs::exists(cache.entryPath("k3")));
    uint64_t total = 0;
    for (const auto& e : entriesIn(dir)) total += fs::file_size(e);
    EXPECT_LE(total, entryBytes * 3);
}

// Three processes fill one empty cache at once; each renders the same pixels, and the entries
// they leave serve a fourth run whole.
TEST(ShaderCache, ProcessesSharingTheFolderStayCorrect) {
    const fs::path dir = freshFolder("concurrent"), cache = dir / "cache";
    std::string cmd;
    for (int i = 0; i < 3; ++i)
        cmd += "OBSCURA_CACHE_DIR=" + cache.string() + " " + binary("obscura-render") + " " + sourcePath("scenes/showcase.gltf") +
               " -o " + (dir / ("p" + std::to_string(i) + ".png")).string() + " --width 96 --height 96 > " +
               (dir / ("p" + std::to_string(i) + ".log")).string() + " 2>&1 & ";
    auto r = runCommand(cmd + "wait");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const CacheRun after = renderWithCache(cache, dir, "after");
    ASSERT_EQ(after.result.exitCode, 0) << after.result.output;
    EXPECT_EQ(after.stats["shaders"]["compiled"].get<int>(), 0);
    EXPECT_EQ(after.stats["shaders"]["damaged"].get<int>(), 0);
    for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(readPng(dir / ("p" + std::to_string(i) + ".png")).pixels == after.image.pixels) << "process " << i;
    for (const auto& e : fs::directory_iterator(cache)) EXPECT_EQ(e.path().extension(), ".spvc") << e.path();
}

TEST(ShaderCache, CacheFolderThatCannotBeWrittenWarnsAndRenders) {
    const fs::path dir = freshFolder("unwritable");
    std::ofstream(dir / "plain").put('x');
    const CacheRun run = renderWithCache(dir / "plain" / "cache", dir, "unwritable");
    ASSERT_EQ(run.result.exitCode, 0) << run.result.output;
    EXPECT_TRUE(contains(run.result.output, "cannot write the shader cache in " + (dir / "plain" / "cache").string()))
        << run.result.output;
    EXPECT_GT(nonBackgroundShare(run.image), 0.2);
}

// HOME that cannot be written (a path under a regular file: root ignores permission bits)
// with no cache variables set: the default cache folder cannot be made.
TEST(ShaderCache, HomeThatCannotBeWrittenWarnsAndRenders) {
    const fs::path dir = freshFolder("home");
    std::ofstream(dir / "plain").put('x');
    const fs::path png = dir / "home.png";
    auto r = runCommand("env -u OBSCURA_CACHE_DIR -u XDG_CACHE_HOME HOME=" + (dir / "plain" / "home").string() + " " +
                        binary("obscura-render") + " " + sourcePath("scenes/showcase.gltf") + " -o " + png.string() +
                        " --width 96 --height 96");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "cannot write the shader cache")) << r.output;
    EXPECT_GT(nonBackgroundShare(readPng(png)), 0.2);
}

} // namespace
} // namespace obscura::test
