#pragma once
// obscura-render's command-line settings, shared by its parts.
#include <cstdint>
#include <string>
#include <vector>

namespace obscura::render_tool {

// How one scene is rendered and compared: the command line's values, which a suite manifest's
// defaults and then the scene's own entry override (suite_manifest.h).
struct SceneSettings {
    uint32_t width = 0, height = 0; // 0: not given (the camera's aspectRatio decides, width 1024)
    std::string background;         // --background; empty: the scene's (or the colour mode's default)
    int camera = -1;
    uint32_t samples = 1;
    std::string color = "srgb";
    std::string lighting;         // --lighting; empty: the scene's default (render_plan.h defaultLightingMode)
    std::string toneMap = "none"; // --tone-map
    std::string tolerance;        // --tolerance's spec; empty: the defaults
};

struct Arguments {
    std::vector<std::string> scenes;
    std::vector<std::string> outputs;
    std::vector<std::string> expects;
    std::string list;
    std::string suite;
    std::string suiteName;         // --suite-name; empty: the manifest's name, else the suite folder's
    std::vector<std::string> only; // --only: these suite tests alone
    bool listTests = false;        // --list-tests: print the suite's tests as JSON and exit
    std::string shard;             // --shard K/N
    std::string results;           // --results FILE.json
    std::string outDir;
    std::string update; // --update[=missing|changed|all]; empty: compare
    std::string junit;
    std::string html;
    SceneSettings settings;
    uint32_t frames = 1;
    std::string stats;
    std::string device;
    bool planOnly = false;
    std::string dumpMaps;
    bool validation = false;
    std::vector<std::string> allowOutside;
    std::string floatOutput;
    uint64_t memoryBudgetMb = 4096;
};

// Exit codes. A batch ends with the most severe code among its scenes: 3, then 5, then 1, then 4.
enum ExitCode : int {
    kSuccess = 0,
    kBadInput = 1,
    kUsage = 2,
    kDeviceFailure = 3,
    kImagesDiffer = 4,
    kIoFailure = 5, // a file could not be written (full disk, a folder that cannot be written, ...)
};

// The more severe of two exit codes (3 > 5 > 2 > 1 > 4 > 0).
int worseExitCode(int a, int b);

} // namespace obscura::render_tool
