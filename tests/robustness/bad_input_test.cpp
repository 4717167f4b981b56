// The bad-input corpus, tests/data/bad (written by tools/dev/scenegen/generate_test_data.py):
// cases.json gives per file the obscura-render arguments and the substrings the message must
// contain (the file, the JSON path or object index, what is wrong). Each file must give exit
// code 1 with that message, within seconds, and no sanitizer report; in-process, loadScene
// and buildRenderPlan must throw InputError with the same message.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/render_plan.h"
#include "scene/gltf_loader.h"
#include "support/image_compare.h"
#include "support/run_command.h"
#include "util/error.h"

namespace obscura::test {
namespace {

struct BadCase {
    std::string file; // relative to tests/data/bad
    std::vector<std::string> expect;
    std::vector<std::string> args;
    std::string stage; // "load" or "render"
    std::string testName;
};

// gtest prints the parameter into each test's name (and ctest's): the file says it all.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

std::string badDir() { return sourcePath("tests/data/bad"); }

std::vector<BadCase> loadCases() {
    std::ifstream in(badDir() + "/cases.json");
    if (!in) return {};
    const auto j = nlohmann::json::parse(in);
    std::vector<BadCase> cases;
    std::set<std::string> names;
    for (const auto& c : j) {
        BadCase b{c["file"], c["expect"].get<std::vector<std::string>>(), c["args"].get<std::vector<std::string>>(), c["stage"],
                  ""};
        std::string name = std::filesystem::path(b.file).stem().string();
        for (char& ch : name)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        if (!b.args.empty()) name += "_with_" + std::to_string(cases.size());
        while (names.count(name)) name += "_";
        names.insert(name);
        b.testName = name;
        cases.push_back(b);
    }
    return cases;
}

const std::vector<BadCase>& cases() {
    static const std::vector<BadCase> all = loadCases();
    return all;
}

// Single quotes for /bin/sh: no expansion of anything in a path.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

bool mentionsSanitizer(const std::string& output) {
    for (const char* marker : {"AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer", "runtime error:"})
        if (output.find(marker) != std::string::npos) return true;
    return false;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ObscuraRenderExitsWithCodeOneAndSaysWhatIsWrong) {
    const BadCase& c = GetParam();
    std::string command = quoted(binary("obscura-render")) + " " + quoted(badDir() + "/" + c.file) + " -o " +
                          quoted(outputDir() + "/bad_input_" + c.testName + ".png");
    for (const auto& a : c.args) command += " " + quoted(a);
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = runCommand(command);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.output;
    for (const auto& s : c.expect) EXPECT_NE(r.output.find(s), std::string::npos) << "expected \"" << s << "\" in:\n" << r.output;
    EXPECT_FALSE(mentionsSanitizer(r.output)) << r.output;
    EXPECT_LT(seconds, 20.0) << "bad input must be refused promptly";
}

// Only the cases the loader refuses ("load"); the others are refused by obscura-render's checks
// before allocation, so this test is not registered for them (rather than always skipped).
std::vector<BadCase> loadStageCases() {
    std::vector<BadCase> out;
    for (const auto& c : cases())
        if (c.stage == "load") out.push_back(c);
    return out;
}

class BadInputAtLoad : public BadInput {};

TEST_P(BadInputAtLoad, LoadSceneThrowsInputErrorWithTheSameMessage) {
    const BadCase& c = GetParam();
    scene::LoadOptions options;
    for (size_t i = 0; i + 1 < c.args.size(); ++i)
        if (c.args[i] == "--memory-budget") options.memoryBudget = std::stoull(c.args[i + 1]) << 20;
    try {
        const scene::Scene s = scene::loadScene(badDir() + "/" + c.file, options);
        (void)buildRenderPlan(s, {});
        FAIL() << c.file << " loaded and planned without an error";
    } catch (const InputError& e) {
        const std::string message = e.what();
        for (const auto& s : c.expect)
            EXPECT_NE(message.find(s), std::string::npos) << "expected \"" << s << "\" in:\n" << message;
    }
    // Any other exception type escapes and fails the test: only InputError means "bad input".
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.testName; });
INSTANTIATE_TEST_SUITE_P(Corpus, BadInputAtLoad, ::testing::ValuesIn(loadStageCases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.testName; });

TEST(BadInputCorpus, HasAtLeastFortyCasesAndEveryFileIsListed) {
    ASSERT_GE(cases().size(), 40u) << "tests/data/bad/cases.json missing or short: run tools/dev/scenegen/generate_test_data.py";
    std::set<std::string> listed;
    for (const auto& c : cases()) listed.insert(c.file);
    for (const auto& entry : std::filesystem::directory_iterator(badDir())) {
        const std::string name = entry.path().filename().string();
        if (name == "cases.json" || name == "escape_link.png") continue; // the manifest; the symlink a case points at
        EXPECT_TRUE(listed.count(name)) << name << " is in tests/data/bad but has no expectation in cases.json";
    }
    for (const auto& c : cases()) {
        EXPECT_FALSE(c.expect.empty()) << c.file;
        const bool absent = c.file == "does_not_exist.gltf";
        EXPECT_EQ(std::filesystem::exists(badDir() + "/" + c.file), !absent) << c.file;
    }
}

} // namespace
} // namespace obscura::test
