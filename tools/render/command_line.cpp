#include "command_line.h"

#include "image/image_compare.h"
#include "shard.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace {

void addSceneOptions(CLI::App& app, Arguments& args) {
    app.add_option("scene", args.scenes, "glTF scenes (.gltf or .glb); each is followed by its -o OUT.png");
    app.add_option("-o,--output", args.outputs, "output PNG of the scene before it (repeat for batch mode)")
        ->allow_extra_args(false);
    app.add_option("--expect", args.expects,
                   "expected PNG of the scene before it: compare, write OUT.diff.png, exit 4 if it differs (give one per scene)")
        ->allow_extra_args(false);
    app.add_option("--list", args.list, "a file of \"SCENE OUTPUT.png [EXPECTED.png]\" lines to render in this process");
    app.add_option("--out-dir", args.outDir, "folder for the outputs of --suite, and of relative -o / --list outputs");
}

void addSuiteOptions(CLI::App& app, Arguments& args) {
    app.add_option("--suite", args.suite,
                   "a folder of scenes (subfolders too) NAME.gltf with expected images NAME.expected.png and an optional "
                   "manifest obscura-suite.json (needs --out-dir)");
    app.add_option("--suite-name", args.suiteName,
                   "the suite's name in the reports (default: the manifest's, else the folder's)");
    app.add_flag("--list-tests", args.listTests, "print the suite's tests (names, labels, skip and known-failure marks) as JSON");
    app.add_option("--only", args.only, "run only this suite test (its name as --list-tests gives it; repeat for several)")
        ->allow_extra_args(false);
    app.add_option("--shard", args.shard,
                   "run the K-th of N shards of the tests (1-based), chosen by a stable hash of each name");
    app.add_option("--results", args.results, "write the run's results as JSON (obscura-render merge-reports reads them)");
    app.add_option("--tolerance", args.settings.tolerance,
                   "comparison bounds, e.g. \"mean=0.5,threshold=8,outliers=0.2%,psnr=40\"; defaults mean 0.5, "
                   "threshold 8, outliers 0.2 %, psnr off");
    app.add_flag("--update{all}", args.update,
                 "write rendered images as expected images: --update=missing (only where none exists), --update=changed "
                 "(only where the image differs) or --update / --update=all (every one)")
        ->check(CLI::IsMember({"missing", "changed", "all"}));
    app.add_option("--junit", args.junit, "write a JUnit XML report (one test case per scene)");
    app.add_option("--html", args.html,
                   "write an HTML report (images copied beside it): expected, actual and difference side by side, failures "
                   "first");
}

void addRenderSettingOptions(CLI::App& app, SceneSettings& settings) {
    app.add_option("--width", settings.width, "image width (default: 1024, or from --height and the camera's aspectRatio)")
        ->check(CLI::Range(1u, 65536u));
    app.add_option("--height", settings.height, "image height (default: from the width and the camera's aspectRatio)")
        ->check(CLI::Range(1u, 65536u));
    app.add_option("--background", settings.background,
                   "what shows where no geometry is drawn: environment, or linear R,G,B,A (overrides the scene)");
    app.add_option("--camera", settings.camera, "camera index (in node order)")->check(CLI::NonNegativeNumber);
    app.add_option("--samples", settings.samples, "MSAA samples (1, 2, 4, 8)")->check(CLI::IsMember({1u, 2u, 4u, 8u, 16u}));
    app.add_option("--color", settings.color, "colour handling: srgb (glTF) or legacy (no sRGB anywhere, as OpenGL 2.1)")
        ->check(CLI::IsMember({"srgb", "legacy"}));
    app.add_option("--lighting", settings.lighting,
                   "lighting of plain glTF materials: pbr (glTF's BRDF with image-based light), fragment (the OpenGL "
                   "lighting equation per pixel) or gl (OpenGL 2.1's fixed function, per vertex); default: pbr for a "
                   "scene that uses no OBSCURA_* extension, else fragment")
        ->check(CLI::IsMember({"pbr", "fragment", "gl"}));
    app.add_option("--tone-map", settings.toneMap,
                   "none (the linear result clamped) or khr-pbr-neutral (the Khronos PBR Neutral tone mapper first)")
        ->check(CLI::IsMember({"none", "khr-pbr-neutral"}));
}

void addRunOptions(CLI::App& app, Arguments& args) {
    app.add_option("--frames", args.frames, "render this many frames (the stats give the steady-state frame time)")
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--stats", args.stats, "write statistics JSON");
    app.add_option("--device", args.device,
                   "Vulkan device name substring (also OBSCURA_DEVICE); without one, render tests (an expected image) use "
                   "lavapipe, other renders a GPU if the machine has one, else lavapipe (its driver alone)");
    app.add_flag("--plan", args.planOnly, "print the render plan and exit without rendering");
    app.add_option("--dump-maps", args.dumpMaps, "write every generated map into this folder");
    app.add_flag("--validation", args.validation, "enable VK_LAYER_KHRONOS_validation (also OBSCURA_VALIDATION=1)");
    app.add_option("--allow-outside", args.allowOutside, "folder outside the scene's own from which URIs may be read");
    app.add_option("--memory-budget", args.memoryBudgetMb,
                   "MiB the scene and the render may take (decoded geometry and images, device images); default 4096")
        ->check(CLI::Range(uint64_t(1), uint64_t(1) << 20));
    app.add_option("--float-output", args.floatOutput, "render to an RGBA32F target, write it as .hdr and fail on NaN/Inf");
}

std::string count(size_t n, const char* what) { return std::to_string(n) + " " + what; }

std::string suiteOptionProblem(const Arguments& args) {
    const bool suite = !args.suite.empty();
    if (!suite && (args.listTests || !args.only.empty())) return "--list-tests and --only need --suite DIR";
    if (suite && !args.listTests && !args.planOnly && args.outDir.empty())
        return "--suite DIR needs --out-dir DIR for the rendered images";
    if (!args.shard.empty()) {
        try {
            (void)parseShard(args.shard);
        } catch (const InputError& e) {
            return e.what();
        }
    }
    return "";
}

} // namespace

void addOptions(CLI::App& app, Arguments& args) {
    addSceneOptions(app, args);
    addSuiteOptions(app, args);
    addRenderSettingOptions(app, args.settings);
    addRunOptions(app, args);
}

std::string usageProblem(const Arguments& args) {
    if (args.scenes.empty() && args.list.empty() && args.suite.empty())
        return "a SCENE (or --list FILE, or --suite DIR) is required";
    if (!args.planOnly && args.floatOutput.empty() && args.outputs.size() != args.scenes.size())
        return "each SCENE needs its -o OUT.png (" + count(args.scenes.size(), "scene(s), ") +
               count(args.outputs.size(), "output(s)); or --plan");
    if (!args.expects.empty() && args.expects.size() != args.scenes.size())
        return "--expect needs one EXPECTED.png per SCENE (" + count(args.scenes.size(), "scene(s), ") +
               count(args.expects.size(), "--expect)");
    if (!args.floatOutput.empty() && (!args.expects.empty() || !args.suite.empty() || !args.update.empty()))
        return "--float-output writes HDR; --expect, --suite and --update compare PNG images";
    if (const std::string problem = suiteOptionProblem(args); !problem.empty()) return problem;
    try {
        (void)parseTolerance(args.settings.tolerance);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const char* const kHelpFooter = R"(Render tests:
  --expect EXPECTED.png compares the image with EXPECTED.png and writes OUT.diff.png beside OUT
  (|actual - expected| x 8). Metric: per channel absolute difference d in 0..255 over RGBA. A scene
  passes when mean(d) <= 0.5, at most 0.2 % of pixels have a channel with d > 8, and (if set)
  PSNR >= the bound; --tolerance "mean=0.5,threshold=8,outliers=0.2%,psnr=0" changes any of them
  (psnr=0: not checked). Each scene prints PASS/FAIL/ERROR with mean, outlier share, PSNR and max.
  --list lines are "SCENE OUT.png [EXPECTED.png]", relative to the list's folder (OUT to --out-dir).
  --suite DIR renders every DIR/SUB/NAME.gltf (.glb) to OUT_DIR/SUB/NAME.png against
  DIR/SUB/NAME.expected.png; the test's name is SUB/NAME.gltf. DIR/obscura-suite.json (the suite
  manifest, docs/render-tests.md) gives settings for all of them and for each one, and skip and
  known-failure marks. --update writes the rendered images as the expected ones (look at them
  before committing): =missing only where none exists, =changed only where the image differs.
  Expected images record the settings, version and device that made them; a run warns when its
  own differ. Render tests use lavapipe unless --device (or OBSCURA_DEVICE) names a device.
  obscura-render merge-reports --junit J.xml --html DIR/index.html RESULTS.json... merges the
  --results of several shards (--shard K/N) into one report.

Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure (or a validation
message, or NaN/Inf with --float-output), 4 an image differs from its expected image, 5 an
I/O error: an output (image, report, stats, --dump-maps) could not be written (full disk, a
folder that cannot be written, an output path that is a folder; the message names the path
and the reason). A batch renders every scene whatever happens to one, prints a line per scene
and a summary, and exits with the most severe code among its scenes: 3, then 5, then 1, then 4.
SIGINT or SIGTERM ends a batch after the scene in flight: the summary and the reports are
written, the scenes not run marked so, and the exit code is 130 (SIGINT) or 143 (SIGTERM).)";

} // namespace obscura::render_tool
