#include "suite.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "shard.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

namespace {

bool isScene(const fs::path& path) {
    const std::string ext = path.extension().string();
    return ext == ".gltf" || ext == ".glb";
}

// Every scene under the folder, by test name.
std::vector<std::string> sceneNamesUnder(const fs::path& folder, const SuiteManifest& manifest) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) throw InputError(folder.string() + ": not a folder (--suite)");
    std::vector<std::string> names;
    fs::recursive_directory_iterator it(folder, error), end;
    for (; !error && it != end; it.increment(error)) {
        const fs::directory_entry& entry = *it;
        if (entry.is_directory() && entry.path().filename().string().rfind('.', 0) == 0) {
            it.disable_recursion_pending(); // .git and other hidden folders hold no tests
            continue;
        }
        if (!entry.is_regular_file() || !isScene(entry.path())) continue;
        const std::string name = entry.path().lexically_relative(folder).generic_string();
        if (!manifest.excludes(name)) names.push_back(name);
    }
    if (error) throw InputError(folder.string() + ": cannot list the folder (" + error.message() + ")");
    if (names.empty()) throw InputError(folder.string() + ": no .gltf or .glb scene in the folder or below it (--suite)");
    std::sort(names.begin(), names.end());
    return names;
}

// A manifest entry for a scene that is not there is a typo or a removed scene: say so.
void checkEntriesNameTests(const SuiteManifest& manifest, const std::vector<std::string>& names) {
    for (const auto& entry : manifest.scenes)
        if (!std::binary_search(names.begin(), names.end(), entry.first))
            throw InputError(manifest.file + ": /scenes/" + entry.first + " names no scene of the suite" +
                             (manifest.excludes(entry.first) ? " (it is excluded)" : ""));
}

std::vector<std::string> labelsOf(const SuiteManifest& manifest, const SceneOverrides* own) {
    std::vector<std::string> labels = manifest.defaults.labels;
    if (own)
        for (const auto& label : own->labels)
            if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    return labels;
}

Job suiteJob(const Arguments& args, const SuiteManifest& manifest, const std::string& name) {
    const fs::path scene = fs::path(args.suite) / name;
    const fs::path relative(name);
    Job job;
    job.name = name;
    job.scene = scene.string();
    job.expected = (scene.parent_path() / (scene.stem().string() + ".expected.png")).string();
    if (!args.outDir.empty())
        job.output = (fs::path(args.outDir) / relative.parent_path() / (relative.stem().string() + ".png")).string();
    job.settings = args.settings;
    manifest.defaults.applyTo(job.settings);
    const auto own = manifest.scenes.find(name);
    const SceneOverrides* overrides = own == manifest.scenes.end() ? nullptr : &own->second;
    if (overrides) {
        overrides->applyTo(job.settings);
        job.skip = overrides->skip;
        job.knownFailure = overrides->knownFailure;
    }
    job.labels = labelsOf(manifest, overrides);
    return job;
}

std::string folderName(const std::string& folder) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(folder), ec);
    if (ec) p = fs::path(folder).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return p.filename().string();
}

// --only: the named tests, in the suite's order; an unknown name is bad input.
std::vector<std::string> selectOnly(const Arguments& args, const std::vector<std::string>& names) {
    if (args.only.empty()) return names;
    for (const auto& wanted : args.only)
        if (!std::binary_search(names.begin(), names.end(), wanted))
            throw InputError("--only " + wanted + ": no such test in the suite " + args.suite + " (obscura-render --suite " +
                             args.suite + " --list-tests lists them)");
    const std::set<std::string> wanted(args.only.begin(), args.only.end());
    std::vector<std::string> selected;
    for (const auto& name : names)
        if (wanted.count(name)) selected.push_back(name);
    return selected;
}

std::string nameOf(const Arguments& args, const SuiteManifest& manifest) {
    if (!args.suiteName.empty()) return args.suiteName;
    return manifest.name.empty() ? folderName(args.suite) : manifest.name;
}

} // namespace

Suite collectSuite(const Arguments& args) {
    Suite suite;
    suite.manifest = readSuiteManifest(args.suite);
    const std::vector<std::string> names = sceneNamesUnder(args.suite, suite.manifest);
    checkEntriesNameTests(suite.manifest, names);
    suite.name = nameOf(args, suite.manifest);
    for (const auto& name : selectOnly(args, names)) suite.jobs.push_back(suiteJob(args, suite.manifest, name));
    suite.jobs = selectShard(std::move(suite.jobs), args.shard);
    return suite;
}

std::string reportSuiteName(const Arguments& args) {
    if (args.suite.empty()) return args.suiteName.empty() ? "obscura-render" : args.suiteName;
    return nameOf(args, readSuiteManifest(args.suite));
}

} // namespace obscura::render_tool
