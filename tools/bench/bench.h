#pragma once
// obscura-bench: shared pieces of the accuracy suite and the performance suite
// (--perf): results, the timing loop, in-memory test scenes.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics.h"
#include "render/frame_renderer.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "vk/context.h"
#include "vk/shader_compiler.h"

namespace obscura::bench {

struct Config {
    bool quick = false;
    std::string only; // run only cases whose technique or name contains this
    std::string outDir;
    std::string selfPath;   // this executable (child processes)
    std::string renderPath; // obscura-render, next to it
    std::string floorPath;  // obscura-bench-floor, next to it (floor_main.cpp)
    std::string sourceDir;  // the repository (scenes/)
    int warmup = 2, runs = 7;
    LightingMode lighting = LightingMode::Fragment; // --lighting: the perf suite's plan option
};

struct FrameTiming {
    Spread wallMs;   // renderFrame, CPU wall clock (record + submit + wait)
    Spread deviceMs; // sum of the frame's passes from timestamp queries
    Spread sceneMs;  // the graphics pass alone (device)
};

struct OneOff {
    double compileMs = 0;    // glslang, this renderer's shaders
    double pipelineMs = 0;   // vkCreate*Pipelines
    double firstFrameMs = 0; // the first renderFrame: lavapipe's JIT of every pipeline + map builds
    double firstMapsMs = 0;  // device time of the map passes in the first frame
    Spread mapBuildMs;       // steady map (re)builds, device time, after invalidate()
};

struct CaseResult {
    std::string technique; // the plot it belongs to
    std::string name;      // unique, e.g. "sphere map 256 k=1 rgba16f"
    nlohmann::json settings;
    bool hasError = false;
    ErrorStats error;
    std::string errorSpace;
    FrameTiming frame;
    OneOff oneOff;
    nlohmann::json extra = nlohmann::json::object();
};

nlohmann::json toJson(const CaseResult& r);

// Renders `scene` with fresh SceneResources and FrameRenderer: one-off costs, then warm-up and timed frames.
// `afterFirstFrame` (may be empty) sees the renderer after its first frame (for readback).
struct MeasureOptions {
    bool timeMapRebuilds = false;
    int warmup = 2, runs = 7;
};
void measure(VulkanContext& ctx, ShaderCompiler& compiler, const scene::Scene& scene, const PlanOptions& plan,
             const RenderOptions& render, const MeasureOptions& mo, CaseResult& out,
             const std::function<void(FrameRenderer&)>& afterFirstFrame = {});

// ---- in-memory scenes (counter-clockwise fronts) ----
// (meshes from scene/procedural.h)
// A scene with one mesh instance, one material, a camera looking from `eye` at `target`.
scene::Scene singleMeshScene(scene::Primitive mesh, const scene::Material& material, glm::vec3 eye, glm::vec3 target, float yfov);
int sphereSlicesForTriangles(int triangles); // slices (stacks = slices / 2) giving about that many

// Eye-space ray direction through the point (px, py) of the image (pixels, y down).
glm::dvec3 eyeRay(const ViewSetup& view, double px, double py, uint32_t width, uint32_t height);

// The suites append to `results` and print one progress line per case.
void runAccuracySuite(const Config& config, VulkanContext& ctx, ShaderCompiler& compiler, std::vector<CaseResult>& results);
void runPerfSuite(const Config& config, VulkanContext& ctx, ShaderCompiler& compiler, std::vector<CaseResult>& results,
                  nlohmann::json& perf);
// Child-process entry (LP_NUM_THREADS comparison): frame timings of one scene, JSON on stdout.
int runFrameChild(const std::string& scenePath, uint32_t size);
// Child-process entry: the floor program of one whole-process phase (floors.cpp), JSON on stdout.
int runFloorChild(const std::string& phase, uint64_t bytes, const std::string& framePng = {});

// The OpenGL fixed-function peer (OSMesa); available() is false when built without it.
struct GlPeer {
    static bool available();
    // Frame wall times (glClear + draws + glFinish) of the scene's texgen materials, ms.
    static Spread frameTimes(const scene::Scene& scene, const ViewSetup& view, uint32_t width, uint32_t height, int warmup,
                             int runs, std::string& note);
};
// Whole-process GL render (RSS, time): load, draw once, and with `outputPng` read back + write the PNG.
int runGlChild(const std::string& scenePath, uint32_t size, const std::string& outputPng);

// A child process: argv with extra environment variables; stdout captured, peak RSS from GNU time.
struct ChildResult {
    int status = -1;
    double wallMs = 0;
    double maxRssMb = 0;
    std::string out;
};
ChildResult runChild(std::vector<std::string> argv, const std::vector<std::pair<std::string, std::string>>& env);

// The speed goals (goals.cpp): each as a ratio against its peer or floor, measured in this run;
// `results` holds the suite's scene rows (their Obscura/GL frame ratios).
void runGoalsSuite(const Config& config, VulkanContext& ctx, ShaderCompiler& compiler, const std::vector<CaseResult>& results,
                   nlohmann::json& perf);

void progress(const std::string& line);
bool selected(const Config& c, const std::string& technique, const std::string& name);

} // namespace obscura::bench
