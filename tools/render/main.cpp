// obscura-render: renders glTF scenes offscreen to PNG, and checks them against expected images.
//   obscura-render SCENE -o OUT.png [--expect EXPECTED.png] [SCENE -o OUT.png ...] [--list FILE]
//                  [--suite DIR --out-dir DIR] [--tolerance SPEC] [--update] [--junit FILE] [--html FILE]
//                  [--width W] [--height H] [--background environment|R,G,B,A] [--camera N] [--samples N] [--frames N] [--stats OUT.json]
//                  [--device NAME] [--color srgb|legacy] [--lighting pbr|fragment|gl] [--tone-map none|khr-pbr-neutral] [--plan] [--dump-maps DIR] [--allow-outside DIR]
//                  [--memory-budget MB] [--float-output OUT.hdr]
// Several scenes render in one process (batch mode), sharing the device and the compiled shaders.
// Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure, 4 an image differs
// from its expected image, 5 an output could not be written; a batch exits with the most severe
// of its scenes' codes (3, 5, 1, 4).
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "batch.h"
#include "jobs.h"
#include "options.h"
#include "image/image_compare.h"
#include "render_job.h"
#include "util/error.h"
#include "util/heap_reuse.h"
#include "util/version.h"
#include "vk/context.h"

namespace {

using namespace obscura::render_tool;

int printPlans(const Arguments& args) {
    const std::vector<Job> jobs = collectJobs(args);
    if (jobs.empty()) throw obscura::InputError("no scene given");
    for (const auto& job : jobs) {
        if (!job.refused.empty()) throw obscura::InputError(job.refused);
        if (jobs.size() > 1) std::cout << job.scene << ":\n";
        const obscura::scene::Scene scene = obscura::scene::loadScene(job.scene, loadOptionsFor(args));
        const obscura::OutputSize size = outputSizeFor(args, scene);
        std::cout << "output: " << size.width << "x" << size.height << "\n"
                  << obscura::buildRenderPlan(scene, planOptionsFor(args)).describe();
    }
    return kSuccess;
}

const char* kFooter = R"(Render tests:
  --expect EXPECTED.png compares the image with EXPECTED.png and writes OUT.diff.png beside OUT
  (|actual - expected| x 8). Metric: per channel absolute difference d in 0..255 over RGBA. A scene
  passes when mean(d) <= 0.5, at most 0.2 % of pixels have a channel with d > 8, and (if set)
  PSNR >= the bound; --tolerance "mean=0.5,threshold=8,outliers=0.2%,psnr=0" changes any of them
  (psnr=0: not checked). Each scene prints PASS/FAIL/ERROR with mean, outlier share, PSNR and max.
  --list lines are "SCENE OUT.png [EXPECTED.png]", relative to the list's folder (OUT to --out-dir).
  --suite DIR renders every DIR/NAME.gltf (.glb) to OUT_DIR/NAME.png against DIR/NAME.expected.png.
  --update writes the rendered images as the expected ones (look at them before committing).

Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure (or a validation
message, or NaN/Inf with --float-output), 4 an image differs from its expected image, 5 an
I/O error: an output (image, report, stats, --dump-maps) could not be written (full disk, a
folder that cannot be written, an output path that is a folder; the message names the path
and the reason). A batch renders every scene whatever happens to one, prints a line per scene
and a summary, and exits with the most severe code among its scenes: 3, then 5, then 1, then 4.
SIGINT or SIGTERM ends a batch after the scene in flight: the summary and the reports are
written, the scenes not run marked so, and the exit code is 130 (SIGINT) or 143 (SIGTERM).)";

} // namespace

int main(int argc, char** argv) {
    obscura::configureHeapForFewPageFaults();
    CLI::App app{"obscura-render: render glTF 2.0 scenes (with the OBSCURA_* extensions) offscreen to PNG"};
    app.footer(kFooter);
    app.set_version_flag(
        "--version", [] { return obscura::versionText("obscura-render", obscura::VulkanContext::describeDefaultDevice()); },
        "print the version, the git revision and the Vulkan device and driver it would use, and exit");
    Arguments args;
    app.add_option("scene", args.scenes, "glTF scenes (.gltf or .glb); each is followed by its -o OUT.png");
    app.add_option("-o,--output", args.outputs, "output PNG of the scene before it (repeat for batch mode)")
        ->allow_extra_args(false);
    app.add_option("--expect", args.expects,
                   "expected PNG of the scene before it: compare, write OUT.diff.png, exit 4 if it differs (give one per scene)")
        ->allow_extra_args(false);
    app.add_option("--tolerance", args.tolerance,
                   "comparison bounds, e.g. \"mean=0.5,threshold=8,outliers=0.2%,psnr=40\"; defaults mean 0.5, "
                   "threshold 8, outliers 0.2 %, psnr off");
    app.add_flag("--update", args.update, "write each rendered image as its expected image instead of comparing");
    app.add_option("--list", args.list, "a file of \"SCENE OUTPUT.png [EXPECTED.png]\" lines to render in this process");
    app.add_option("--suite", args.suite,
                   "a folder of scenes NAME.gltf with expected images NAME.expected.png (needs --out-dir)");
    app.add_option("--out-dir", args.outDir, "folder for the outputs of --suite, and of relative -o / --list outputs");
    app.add_option("--junit", args.junit, "write a JUnit XML report (one test case per scene)");
    app.add_option("--html", args.html, "write an HTML report: expected, actual and difference side by side, failures first");
    app.add_option("--width", args.width, "image width (default: 1024, or from --height and the camera's aspectRatio)")
        ->check(CLI::Range(1u, 65536u));
    app.add_option("--height", args.height, "image height (default: from the width and the camera's aspectRatio)")
        ->check(CLI::Range(1u, 65536u));
    app.add_option("--background", args.background,
                   "what shows where no geometry is drawn: environment, or linear R,G,B,A (overrides the scene)");
    app.add_option("--camera", args.camera, "camera index (in node order)")->check(CLI::NonNegativeNumber);
    app.add_option("--samples", args.samples, "MSAA samples (1, 2, 4, 8)")->check(CLI::IsMember({1u, 2u, 4u, 8u, 16u}));
    app.add_option("--frames", args.frames, "render this many frames (the stats give the steady-state frame time)")
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--stats", args.stats, "write statistics JSON");
    app.add_option("--device", args.device,
                   "Vulkan device name substring (also OBSCURA_DEVICE); without one a GPU if the machine has one, else lavapipe "
                   "(its driver alone)");
    app.add_option("--color", args.color, "colour handling: srgb (glTF) or legacy (no sRGB anywhere, as OpenGL 2.1)")
        ->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_option("--lighting", args.lighting,
                   "lighting of plain glTF materials: pbr (glTF's BRDF with image-based light), fragment (the OpenGL "
                   "lighting equation per pixel) or gl (OpenGL 2.1's fixed function, per vertex); default: pbr for a "
                   "scene that uses no OBSCURA_* extension, else fragment")
        ->check(CLI::IsMember({"pbr", "fragment", "gl"}));
    app.add_option("--tone-map", args.toneMap,
                   "none (the linear result clamped) or khr-pbr-neutral (the Khronos PBR Neutral tone mapper first)")
        ->check(CLI::IsMember({"none", "khr-pbr-neutral"}));
    app.add_flag("--plan", args.planOnly, "print the render plan and exit without rendering");
    app.add_option("--dump-maps", args.dumpMaps, "write every generated map into this folder");
    app.add_flag("--validation", args.validation, "enable VK_LAYER_KHRONOS_validation (also OBSCURA_VALIDATION=1)");
    app.add_option("--allow-outside", args.allowOutside, "folder outside the scene's own from which URIs may be read");
    app.add_option("--memory-budget", args.memoryBudgetMb,
                   "MiB the scene and the render may take (decoded geometry and images, device images); default 4096")
        ->check(CLI::Range(uint64_t(1), uint64_t(1) << 20));
    app.add_option("--float-output", args.floatOutput, "render to an RGBA32F target, write it as .hdr and fail on NaN/Inf");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kSuccess : kUsage;
    }
    auto usage = [](const std::string& message) {
        std::fprintf(stderr, "obscura-render: %s; --help lists the options\n", message.c_str());
        return kUsage;
    };
    if (args.scenes.empty() && args.list.empty() && args.suite.empty())
        return usage("a SCENE (or --list FILE, or --suite DIR) is required");
    if (!args.planOnly && args.floatOutput.empty() && args.outputs.size() != args.scenes.size())
        return usage("each SCENE needs its -o OUT.png (" + std::to_string(args.scenes.size()) + " scene(s), " +
                     std::to_string(args.outputs.size()) + " output(s)); or --plan");
    if (!args.expects.empty() && args.expects.size() != args.scenes.size())
        return usage("--expect needs one EXPECTED.png per SCENE (" + std::to_string(args.scenes.size()) + " scene(s), " +
                     std::to_string(args.expects.size()) + " --expect)");
    if (!args.suite.empty() && args.outDir.empty()) return usage("--suite DIR needs --out-dir DIR for the rendered images");
    if (!args.floatOutput.empty() && (!args.expects.empty() || !args.suite.empty() || args.update))
        return usage("--float-output writes HDR; --expect, --suite and --update compare PNG images");
    try {
        (void)obscura::parseTolerance(args.tolerance);
    } catch (const obscura::InputError& e) {
        return usage(e.what());
    }
    try {
        if (args.planOnly) return printPlans(args);
        return runBatch(args);
    } catch (const obscura::InputError& e) {
        std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
        return kBadInput;
    } catch (const obscura::IoError& e) {
        std::fprintf(stderr, "obscura-render: I/O error: %s\n", e.what());
        return kIoFailure;
    } catch (const obscura::DeviceError& e) {
        std::fprintf(stderr, "obscura-render: device error: %s\n", e.what());
        return kDeviceFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
        return kDeviceFailure;
    }
}
