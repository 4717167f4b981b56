#pragma once
// A suite's manifest, DIR/obscura-suite.json (schema: docs/render-tests/obscura-suite.schema.json):
// the suite's name, settings for every scene, each scene's own settings (size, camera, lighting,
// colour, tone map, background, tolerance, labels) and its skip or known-failure mark, and the
// paths that are not tests. Checked against the schema (valijson) when read: every error in one
// InputError naming the file and the JSON path.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "options.h"

namespace obscura::render_tool {

// What a manifest entry sets; what it leaves out keeps the value before it.
struct SceneOverrides {
    std::optional<uint32_t> width, height, samples;
    std::optional<int> camera;
    std::optional<std::string> color, lighting, toneMap, background, tolerance;
    std::vector<std::string> labels;
    std::string skip;         // not empty: the test is not rendered, for this reason
    std::string knownFailure; // not empty: a difference is reported with this reason, exit 0

    void applyTo(SceneSettings& settings) const;
};

struct SuiteManifest {
    std::string file; // the manifest's path; empty: the suite has none (every setting from the command line)
    std::string name; // empty: not given
    SceneOverrides defaults;
    std::map<std::string, SceneOverrides> scenes; // by test name
    std::vector<std::string> exclude;             // test names or folders, relative to the suite

    bool excludes(const std::string& testName) const;
};

inline constexpr const char* kSuiteManifestName = "obscura-suite.json";

// Reads DIR/obscura-suite.json; a suite without one gets an empty manifest.
SuiteManifest readSuiteManifest(const std::filesystem::path& suiteFolder);

// The schema's text (embedded at build time by cmake/EmbedTextFile.cmake).
const char* suiteManifestSchemaText();

} // namespace obscura::render_tool
