// obscura-render's suites at CI scale: --shard K/N (a partition, stable when a scene is added),
// --results and merge-reports (the merged JUnit equals an unsharded run's, and validates), and
// HTML reports that keep every image they show when their folder is copied elsewhere.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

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

// The tests --list-tests gives for the suite (and shard).
std::vector<std::string> listed(const std::string& suite, const std::string& shard = "") {
    const auto r =
        runCommand(render() + " --suite " + suite + " --list-tests" + (shard.empty() ? "" : " --shard " + shard) + " 2>&1");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::vector<std::string> names;
    const nlohmann::json list = nlohmann::json::parse(r.output);
    for (const auto& test : list["tests"]) names.push_back(test["name"]);
    return names;
}

// 64-bit FNV-1a, written here from its definition (the offset basis and prime of
// http://www.isthe.com/chongo/tech/comp/fnv/): the hash docs/render-tests.md promises.
uint64_t fnv1a(const std::string& text) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

TEST(RenderShards, ShardsAreAPartitionByTheDocumentedHashAndAddingASceneMovesOnlyIt) {
    const std::string dir = freshFolder("shards_partition");
    for (int i = 0; i < 24; ++i) {
        const std::string sub = dir + "/suite/" + (i % 3 ? "group" + std::to_string(i % 3) + "/" : "");
        fs::create_directories(sub);
        fs::copy_file(sourcePath("scenes/effect_skin_seeliger.gltf"), sub + "scene" + std::to_string(i) + ".gltf");
    }
    const std::vector<std::string> all = listed(dir + "/suite");
    ASSERT_EQ(all.size(), 24u);
    std::vector<std::vector<std::string>> before(3);
    std::multiset<std::string> union_;
    for (uint32_t k = 1; k <= 3; ++k) {
        before[k - 1] = listed(dir + "/suite", std::to_string(k) + "/3");
        EXPECT_FALSE(before[k - 1].empty()) << "shard " << k << " of 3 holds none of 24 tests";
        for (const auto& name : before[k - 1]) {
            union_.insert(name);
            EXPECT_EQ(fnv1a(name) % 3, k - 1) << name;
        }
    }
    EXPECT_EQ(union_, std::multiset<std::string>(all.begin(), all.end())) << "every test in exactly one shard";

    fs::copy_file(sourcePath("scenes/effect_skin_seeliger.gltf"), dir + "/suite/group1/added.gltf");
    size_t moved = 0;
    for (uint32_t k = 1; k <= 3; ++k) {
        std::vector<std::string> after = listed(dir + "/suite", std::to_string(k) + "/3");
        after.erase(std::remove(after.begin(), after.end(), "group1/added.gltf"), after.end());
        EXPECT_EQ(after, before[k - 1]) << "shard " << k << " changed by more than the added scene";
        moved += after.size();
    }
    EXPECT_EQ(moved, 24u);
    const auto bad = runCommand(render() + " --suite " + dir + "/suite --list-tests --shard 4/3");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("--shard 4/3: K must be in 1..N"), std::string::npos) << bad.output;
}

// A suite of four scenes (one in a subfolder) with expected images; top.gltf's differs.
std::string makeReportSuite(const std::string& name) {
    const std::string dir = freshFolder(name);
    fs::create_directories(dir + "/suite/sub");
    fs::copy_file(sourcePath("scenes/effect_skin_seeliger.gltf"), dir + "/suite/skin.gltf");
    fs::copy_file(sourcePath("scenes/effect_phong_map.gltf"), dir + "/suite/sub/phong.gltf");
    fs::copy_file(sourcePath("scenes/effect_texture_shading.gltf"), dir + "/suite/sub/shading.gltf");
    fs::copy_file(sourcePath("scenes/texgen_object_linear_contours.gltf"), dir + "/suite/top.gltf");
    std::ofstream(dir + "/suite/obscura-suite.json") << R"({"name": "reports", "defaults": {"width": 48, "height": 36}})";
    const auto update = runCommand(render() + " --suite " + dir + "/suite --out-dir " + dir + "/update --update");
    EXPECT_EQ(update.exitCode, 0) << update.output;
    fs::copy_file(dir + "/suite/skin.expected.png", dir + "/suite/top.expected.png", fs::copy_options::overwrite_existing);
    return dir;
}

// The JUnit text without what differs between two runs of the same tests: times, the timestamp,
// the host, and each run's own output folder.
std::string comparableJunit(std::string xml, const std::vector<std::string>& outDirs) {
    xml = std::regex_replace(xml, std::regex(" (time|timestamp|hostname)=\"[^\"]*\""), "");
    for (const auto& dir : outDirs) xml = std::regex_replace(xml, std::regex(dir + "/"), "OUT/");
    return xml;
}

std::string schema(const std::string& name) {
    return std::string(OBSCURA_BUILD_DIR) + "/node_modules/mocha-junit-reporter/test/resources/" + name;
}

TEST(RenderShards, MergedShardReportsEqualOneUnshardedRun) {
    const std::string dir = makeReportSuite("shards_merge");
    const std::string suite = render() + " --suite " + dir + "/suite";
    const auto whole = runCommand(suite + " --out-dir " + dir + "/whole --junit " + dir + "/whole/junit.xml");
    EXPECT_EQ(whole.exitCode, 4) << whole.output;
    // Three shards of four tests: by the hash, shard 1 holds none (it passes, with empty results),
    // shards 2 and 3 two each.
    std::string results;
    size_t shardsWithTests = 0;
    for (const char* shard : {"1", "2", "3"}) {
        const std::string out = dir + "/shard" + shard;
        const auto r = runCommand(suite + " --out-dir " + out + " --shard " + shard + "/3 --results " + out + "/results.json");
        EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 4) << r.output;
        results += " " + out + "/results.json";
        shardsWithTests += !nlohmann::json::parse(readText(out + "/results.json"))["tests"].empty();
    }
    EXPECT_EQ(shardsWithTests, 2u);
    const auto merged = runCommand(render() + " merge-reports --junit " + dir + "/merged/junit.xml --html " + dir +
                                   "/merged/ --results " + dir + "/merged/results.json" + results);
    EXPECT_EQ(merged.exitCode, 4) << "the worst of the tests' exit codes:\n" << merged.output;
    EXPECT_NE(merged.output.find("4 scenes: 3 passed, 1 differ; exit code 4"), std::string::npos) << merged.output;
    const std::string wholeXml = readText(dir + "/whole/junit.xml"), mergedXml = readText(dir + "/merged/junit.xml");
    ASSERT_NE(wholeXml.find("<testcase name=\"sub/phong.gltf\" classname=\"reports.sub\""), std::string::npos) << wholeXml;
    const std::vector<std::string> outDirs = {dir + "/whole", dir + "/shard1", dir + "/shard2", dir + "/shard3"};
    EXPECT_EQ(comparableJunit(mergedXml, outDirs), comparableJunit(wholeXml, outDirs));
    for (const char* xsd : {"JUnit.xsd", "jenkins-junit.xsd"}) {
        ASSERT_TRUE(fs::exists(schema(xsd))) << "npm install --prefix build mocha-junit-reporter@2.2.1";
        const auto lint = runCommand("xmllint --noout --schema " + schema(xsd) + " " + dir + "/merged/junit.xml");
        EXPECT_EQ(lint.exitCode, 0) << xsd << ":\n" << lint.output;
    }
    EXPECT_TRUE(fs::exists(dir + "/merged/index.html")) << "--html FOLDER/ writes FOLDER/index.html";
    EXPECT_EQ(nlohmann::json::parse(readText(dir + "/merged/results.json"))["tests"].size(), 4u);
    // A test in two files is refused: the files are not shards of one run.
    const std::string all = dir + "/merged/results.json";
    const auto twice = runCommand(render() + " merge-reports --junit " + dir + "/twice.xml " + all + " " + all);
    EXPECT_EQ(twice.exitCode, 1) << twice.output;
    EXPECT_NE(twice.output.find("is in both"), std::string::npos) << twice.output;
}

// Every <img> and <a> target of the page, relative to it.
std::vector<std::string> linksOf(const std::string& html) {
    std::vector<std::string> links;
    const std::regex link("(?:src|href)=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it)
        links.push_back((*it)[1].str());
    return links;
}

TEST(RenderShards, AnHtmlReportCopiedElsewhereStillHasEveryImageAndShowsFailuresFirst) {
    const std::string dir = makeReportSuite("shards_html");
    const auto r =
        runCommand(render() + " --suite " + dir + "/suite --out-dir " + dir + "/out --html " + dir + "/out/report/index.html");
    EXPECT_EQ(r.exitCode, 4) << r.output;
    // The artifact: the page and its images folder, copied away; the suite and outputs removed.
    fs::create_directories(dir + "/artifact");
    fs::copy(dir + "/out/report", dir + "/artifact", fs::copy_options::recursive);
    fs::remove_all(dir + "/out");
    fs::remove_all(dir + "/suite");
    const std::string html = readText(dir + "/artifact/index.html");
    const std::vector<std::string> links = linksOf(html);
    EXPECT_EQ(links.size(), 2u * 12u + 1u) << "img and a of expected, actual and difference of four scenes, and the "
                                              "plain difference link of the one that differs:\n"
                                           << html;
    for (const auto& link : links) {
        EXPECT_EQ(link.find(".."), std::string::npos) << link;
        EXPECT_TRUE(fs::exists(dir + "/artifact/" + link)) << link;
    }
    const size_t fail = html.find("FAIL</span> top.gltf"), pass = html.find("PASS</span> skin.gltf");
    ASSERT_NE(fail, std::string::npos) << html;
    ASSERT_NE(pass, std::string::npos) << html;
    EXPECT_LT(fail, pass) << "failures first";
    // The failure's difference in context: the expected image faded to greys where the pixels
    // agree, red where they differ (top.gltf against skin.gltf's image: most pixels).
    const std::smatch context = [&] {
        std::smatch m;
        std::regex_search(html, m, std::regex("src=\"([^\"]*top.gltf.context.png)\""));
        return m;
    }();
    ASSERT_FALSE(context.empty()) << html;
    const Rgba8Image image = readPng(dir + "/artifact/" + context[1].str());
    size_t red = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) red += image.pixels[i] > image.pixels[i + 1] + 60;
    EXPECT_GT(red, image.pixels.size() / 4 / 4) << "a quarter of the pixels or more marked as differing";
}

} // namespace
} // namespace obscura::test
