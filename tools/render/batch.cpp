#include "batch.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sys/resource.h>

#include "image/image_compare.h"
#include "interrupt.h"
#include "outcome.h"
#include "render_job.h"
#include "scene_prefetch.h"
#include "reports.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/formatted.h"
#include "vk/fault_injection.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Outputs may name folders that do not exist yet (a CI job's fresh output folder).
void createParentFolder(const std::string& file) {
    const fs::path parent = fs::path(file).parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    fs::create_directories(parent, ec);
}

bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0";
}

ContextOptions contextOptionsFor(const Arguments& args) {
    ContextOptions options;
    options.validation = args.validation || envFlag("OBSCURA_VALIDATION");
    options.synchronizationValidation = envFlag("OBSCURA_SYNC_VALIDATION");
    options.deviceFilter =
        !args.device.empty() ? args.device : (std::getenv("OBSCURA_DEVICE") ? std::getenv("OBSCURA_DEVICE") : "");
    return options;
}

// Compares the rendered image with the job's expected image (or writes it with --update).
void checkExpectation(const Arguments& args, const CompareTolerance& tolerance, const Rgba8Image& image, JobOutcome& o) {
    const Job& job = o.job;
    if (job.expected.empty()) return;
    if (args.update) {
        writePng(job.expected, image);
        o.status = Status::Updated;
        o.message = "wrote " + job.expected;
        if (nonBackgroundShare(image) < 0.01) o.message += " (warning: the image is one flat colour; look at it)";
        return;
    }
    std::error_code ec;
    if (!fs::exists(job.expected, ec))
        throw InputError(job.expected + ": no expected image (--update renders and writes it; look at it before committing)");
    const Rgba8Image expected = readPng(job.expected);
    const CompareResult r = compareImages(image, expected, tolerance);
    o.comparison = r;
    if (!job.output.empty()) {
        o.diff = diffPathFor(job.output);
        writePng(o.diff, diffImage(image, expected));
    }
    o.status = r.passed ? Status::Passed : Status::Differs;
    o.message = r.passed ? r.describe() : r.explain(tolerance);
}

std::string summaryLine(const std::vector<JobOutcome>& outcomes, int exitCode) {
    size_t counts[8] = {};
    for (const auto& o : outcomes) counts[size_t(o.status)]++;
    std::string s = std::to_string(outcomes.size()) + (outcomes.size() == 1 ? " scene: " : " scenes: ");
    std::vector<std::string> parts;
    auto add = [&](Status st, const char* what) {
        if (counts[size_t(st)]) parts.push_back(std::to_string(counts[size_t(st)]) + " " + what);
    };
    add(Status::Passed, "passed");
    add(Status::Differs, "differ");
    add(Status::BadInput, "bad input");
    add(Status::DeviceFailure, "device error");
    add(Status::IoFailure, "I/O error");
    add(Status::Updated, "updated");
    add(Status::Rendered, "rendered");
    add(Status::NotRun, "not run");
    for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
    if (interruptSignal()) s += std::string(" (interrupted by ") + signalName(interruptSignal()) + ")";
    return s + "; exit code " + std::to_string(exitCode);
}

} // namespace

int runBatch(const Arguments& args) {
    const auto totalStart = Clock::now();
    const InterruptHandling interrupts;
    const CompareTolerance tolerance = parseTolerance(args.tolerance);
    if (!args.outDir.empty()) {
        std::error_code ec;
        fs::create_directories(args.outDir, ec);
        if (ec) throw ioError("create the folder", args.outDir, ec);
    }
    const std::vector<Job> jobs = collectJobs(args);
    if (jobs.empty()) throw InputError("no scene given");
    for (const auto& job : jobs)
        if (job.refused.empty() && job.output.empty() && args.floatOutput.empty() && job.expected.empty())
            throw InputError(job.scene + ": no output file for this scene (give -o OUT.png after it)");

    // The device is created once; after a device error it is created again for the next job.
    const ContextOptions contextOptions = contextOptionsFor(args);
    std::unique_ptr<VulkanContext> ctx;
    std::string deviceName;
    bool validationEnabled = contextOptions.validation;
    double initSeconds = 0;
    uint32_t deviceStarts = 0;
    ShaderCompiler compiler;
    uint32_t validationMessages = 0;

    std::vector<JobOutcome> outcomes;
    const bool reportEachJob = jobs.size() > 1 || !args.expects.empty() || !args.list.empty() || !args.suite.empty() ||
                               args.update || !args.junit.empty() || !args.html.empty();
    // Job i's scene is read while the device starts (i = 0) or while job i - 1 renders.
    ScenePrefetch next(args, jobs[0]);
    for (size_t i = 0; i < jobs.size(); ++i) {
        const Job& job = jobs[i];
        if (interruptSignal()) {
            // The rest are not run: the reports list them as such.
            for (size_t j = i; j < jobs.size(); ++j) {
                JobOutcome skipped;
                skipped.job = jobs[j];
                skipped.status = Status::NotRun;
                skipped.message = std::string("not run: the batch was interrupted by ") + signalName(interruptSignal());
                skipped.stats = {{"scene", jobs[j].scene}, {"not_run", true}};
                outcomes.push_back(std::move(skipped));
            }
            break;
        }
        ScenePrefetch current = std::move(next);
        auto readNext = [&] {
            if (i + 1 < jobs.size() && !next.started()) next = ScenePrefetch(args, jobs[i + 1]);
        };
        JobOutcome o;
        o.job = job;
        const auto start = Clock::now();
        try {
            if (!job.refused.empty()) throw InputError(job.refused);
            if (!ctx) {
                const auto t = Clock::now();
                ctx = std::make_unique<VulkanContext>(contextOptions);
                deviceStarts++;
                initSeconds += secondsSince(t);
                deviceName = ctx->deviceName();
                validationEnabled = ctx->validationEnabled();
            }
            const LoadedScene loaded = current.take();
            readNext();
            createParentFolder(job.output);
            if (args.update) createParentFolder(job.expected);
            const uint32_t messagesBefore = ctx->validationMessageCount();
            RenderedJob rendered = renderJob(*ctx, compiler, args, job, loaded);
            o.stats = std::move(rendered.stats);
            const uint32_t messages = ctx->validationMessageCount() - messagesBefore;
            validationMessages += messages;
            if (messages) throw DeviceError(std::to_string(messages) + " validation message(s) while rendering " + job.scene);
            if (rendered.nonFiniteValues)
                throw DeviceError(job.scene + ": " + std::to_string(rendered.nonFiniteValues) +
                                  " NaN or Inf values in the float target");
            if (args.floatOutput.empty()) checkExpectation(args, tolerance, rendered.image, o);
        } catch (const InputError& e) {
            o.status = Status::BadInput;
            o.message = e.what();
        } catch (const IoError& e) {
            o.status = Status::IoFailure; // the device is fine: the next scene uses it
            o.message = e.what();
        } catch (const DeviceError& e) {
            o.status = Status::DeviceFailure;
            o.message = e.what();
            ctx.reset();
        } catch (const std::exception& e) {
            o.status = Status::DeviceFailure;
            o.message = e.what();
        }
        readNext(); // after a failed job too
        o.seconds = secondsSince(start);
        if (o.stats.is_null()) o.stats = {{"scene", job.scene}, {"error", o.message}, {"exit_code", o.exitCode()}};
        // "[3/40 2.1s]": the scene's place in the batch and the time since the batch started.
        if (reportEachJob)
            std::cout << "obscura-render: " << formatted("[%zu/%zu %.1fs] ", i + 1, jobs.size(), secondsSince(totalStart))
                      << o.line() << std::endl;
        else if (o.status == Status::BadInput)
            std::fprintf(stderr, "obscura-render: error: %s\n", o.message.c_str());
        else if (o.status == Status::DeviceFailure)
            std::fprintf(stderr, "obscura-render: device error: %s\n", o.message.c_str());
        else if (o.status == Status::IoFailure)
            std::fprintf(stderr, "obscura-render: I/O error: %s\n", o.message.c_str());
        outcomes.push_back(std::move(o));
    }

    int exitCode = kSuccess;
    for (const auto& o : outcomes) exitCode = worseExitCode(exitCode, o.exitCode());
    // An interrupted batch exits as the signal asks (130 for SIGINT, 143 for SIGTERM), whatever
    // its scenes gave.
    if (interruptSignal()) exitCode = 128 + interruptSignal();
    const std::string summary = summaryLine(outcomes, exitCode);

    ReportContext report;
    report.device = deviceName;
    report.tolerance = tolerance;
    report.seconds = secondsSince(totalStart);
    report.summary = summary;
    auto writeReport = [&](const std::string& file, const std::string& text) {
        try {
            createParentFolder(file);
            writeTextFile(file, text);
        } catch (const IoError& e) {
            std::fprintf(stderr, "obscura-render: I/O error: %s\n", e.what());
            exitCode = worseExitCode(exitCode, kIoFailure);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
            exitCode = worseExitCode(exitCode, kDeviceFailure);
        }
    };
    if (!args.junit.empty()) writeReport(args.junit, junitXml(outcomes, report));
    if (!args.html.empty()) writeReport(args.html, htmlReport(outcomes, report, fs::path(args.html).parent_path().string()));

    if (!args.stats.empty()) {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        nlohmann::json stats;
        if (outcomes.size() == 1) {
            stats = outcomes[0].stats;
            stats["timings_ms"]["init"] = initSeconds * 1000.0;
            stats["timings_ms"]["total"] = secondsSince(totalStart) * 1000.0;
        } else {
            stats["jobs"] = nlohmann::json::array();
            for (const auto& o : outcomes) stats["jobs"].push_back(o.stats);
            stats["timings_ms"] = {{"init", initSeconds * 1000.0}, {"total", secondsSince(totalStart) * 1000.0}};
        }
        stats["device"] = deviceName;
        stats["device_starts"] = deviceStarts; // 1, plus one after each device error
        const VulkanCallCounts calls = vulkanCallCounts();
        stats["vulkan_calls"] = {{"allocations", calls.allocations}, {"submits", calls.submits}, {"waits", calls.waits}};
        stats["validation"] = {{"enabled", validationEnabled}, {"messages", validationMessages}};
        stats["peak_rss_bytes"] = int64_t(usage.ru_maxrss) * 1024;
        writeReport(args.stats, stats.dump(2) + "\n");
    }
    if (reportEachJob || interruptSignal()) std::cout << "obscura-render: " << summary << std::endl;
    return interruptSignal() ? 128 + interruptSignal() : exitCode;
}

} // namespace obscura::render_tool
