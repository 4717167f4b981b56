// obscura-render: renders glTF scenes offscreen to PNG, and checks them against expected images.
//   obscura-render SCENE -o OUT.png [--expect EXPECTED.png] [SCENE -o OUT.png ...] [--list FILE]
//                  [--suite DIR --out-dir DIR [--list-tests] [--only NAME] [--shard K/N] [--suite-name NAME]]
//                  [--tolerance SPEC] [--update[=missing|changed|all]] [--junit FILE] [--html FILE] [--results FILE.json]
//                  [--width W] [--height H] [--background environment|R,G,B,A] [--camera N] [--samples N] [--frames N] [--stats OUT.json]
//                  [--device NAME] [--color srgb|legacy] [--lighting pbr|fragment|gl] [--tone-map none|khr-pbr-neutral] [--plan] [--dump-maps DIR] [--allow-outside DIR]
//                  [--memory-budget MB] [--float-output OUT.hdr]
//   obscura-render merge-reports [--junit FILE] [--html FILE] [--suite-name NAME] RESULTS.json...
// Several scenes render in one process (batch mode), sharing the device and the compiled shaders.
// Exit codes: 0 success, 1 bad input, 2 usage, 3 device or Vulkan failure, 4 an image differs
// from its expected image, 5 an output could not be written; a batch exits with the most severe
// of its scenes' codes (3, 5, 1, 4).
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>

#include "batch.h"
#include "command_line.h"
#include "jobs.h"
#include "list_tests.h"
#include "merge_reports.h"
#include "options.h"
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
        const obscura::OutputSize size = outputSizeFor(job.settings, scene);
        std::cout << "output: " << size.width << "x" << size.height << "\n"
                  << obscura::buildRenderPlan(scene, planOptionsFor(job.settings)).describe();
    }
    return kSuccess;
}

// Runs `work`, turning what it throws into the exit code and a line on stderr.
int withExitCodes(const std::function<int()>& work) {
    try {
        return work();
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

int run(const Arguments& args) {
    if (args.listTests) return printTestList(args);
    if (args.planOnly) return printPlans(args);
    return runBatch(args);
}

} // namespace

int main(int argc, char** argv) {
    obscura::configureHeapForFewPageFaults();
    if (argc > 1 && std::strcmp(argv[1], "merge-reports") == 0) return mergeReports(argc - 1, argv + 1);
    CLI::App app{"obscura-render: render glTF 2.0 scenes (with the OBSCURA_* extensions) offscreen to PNG"};
    app.footer(kHelpFooter);
    app.set_version_flag(
        "--version", [] { return obscura::versionText("obscura-render", obscura::VulkanContext::describeDefaultDevice()); },
        "print the version, the git revision and the Vulkan device and driver it would use, and exit");
    Arguments args;
    addOptions(app, args);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kSuccess : kUsage;
    }
    if (const std::string problem = usageProblem(args); !problem.empty()) {
        std::fprintf(stderr, "obscura-render: %s; --help lists the options\n", problem.c_str());
        return kUsage;
    }
    return withExitCodes([&] { return run(args); });
}
