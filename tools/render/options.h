#pragma once
// obscura-render's command-line settings, shared by its parts.
#include <cstdint>
#include <string>
#include <vector>

namespace obscura::render_tool {

struct Arguments {
    std::vector<std::string> scenes;
    std::vector<std::string> outputs;
    std::vector<std::string> expects;
    std::string list;
    std::string suite;
    std::string outDir;
    std::string tolerance;
    bool update = false;
    std::string junit;
    std::string html;
    uint32_t width = 0, height = 0; // 0: not given (the camera's aspectRatio decides, width 1024)
    std::string background;         // --background; empty: the scene's (or the colour mode's default)
    int camera = -1;
    uint32_t samples = 1;
    uint32_t frames = 1;
    std::string stats;
    std::string device;
    std::string color = "srgb";
    std::string lighting;         // --lighting; empty: the scene's default (render_plan.h defaultLightingMode)
    std::string toneMap = "none"; // --tone-map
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
