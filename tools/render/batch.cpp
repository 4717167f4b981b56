#include "batch.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <sys/resource.h>

#include "expectation.h"
#include "image/image_compare.h"
#include "interrupt.h"
#include "outcome.h"
#include "render_job.h"
#include "scene_prefetch.h"
#include "report_files.h"
#include "suite.h"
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

// Render tests (a job with an expected image) run on lavapipe unless a device is named, so that
// expected images made on one runner pass on another, with or without a GPU.
ContextOptions contextOptionsFor(const Arguments& args, const std::vector<Job>& jobs) {
    ContextOptions options;
    options.validation = args.validation || envFlag("OBSCURA_VALIDATION");
    options.synchronizationValidation = envFlag("OBSCURA_SYNC_VALIDATION");
    options.deviceFilter =
        !args.device.empty() ? args.device : (std::getenv("OBSCURA_DEVICE") ? std::getenv("OBSCURA_DEVICE") : "");
    bool renderTests = false;
    for (const Job& job : jobs) renderTests = renderTests || !job.expected.empty();
    options.lavapipeOnly = options.deviceFilter.empty() && renderTests;
    return options;
}

// --update: what was written, "--update=missing wrote 2 expected images (2 new); 3 left as they were".
std::string updateSummary(const Arguments& args, const std::vector<JobOutcome>& outcomes) {
    size_t fresh = 0, changed = 0, same = 0, kept = 0;
    for (const auto& o : outcomes) {
        fresh += o.written == "new";
        changed += o.written == "changed";
        same += o.written == "same";
        kept +=
            o.written.empty() && (o.status == Status::Passed || o.status == Status::Differs || o.status == Status::KnownFailure);
    }
    const size_t written = fresh + changed + same;
    return "--update=" + args.update + " wrote " + std::to_string(written) + " expected image" + (written == 1 ? "" : "s") +
           " (" + std::to_string(fresh) + " new, " + std::to_string(changed) + " changed, " + std::to_string(same) +
           " the same); " + std::to_string(kept) + " compared and left as they were";
}

std::string interruptedBy() { return interruptSignal() ? signalName(interruptSignal()) : ""; }

// The device, created at the first job that renders, and again after a device error.
struct DeviceSession {
    ContextOptions options;
    std::unique_ptr<VulkanContext> ctx;
    ShaderCompiler compiler;
    RunDevice run;
    bool validationEnabled = false;
    double initSeconds = 0;
    uint32_t starts = 0;
    uint32_t validationMessages = 0;

    VulkanContext& device() {
        if (!ctx) {
            const auto t = Clock::now();
            ctx = std::make_unique<VulkanContext>(options);
            starts++;
            initSeconds += secondsSince(t);
            run = {ctx->deviceName(), ctx->driverDescription()};
            validationEnabled = ctx->validationEnabled();
        }
        return *ctx;
    }
};

class Batch {
public:
    explicit Batch(const Arguments& args) : args_(args) {}
    int run();

private:
    std::vector<Job> collectRunnableJobs() const;
    void runJobs();
    JobOutcome runJob(size_t i, ScenePrefetch& current, ScenePrefetch& next);
    void renderAndCheck(const Job& job, ScenePrefetch& current, const std::function<void()>& readNext, JobOutcome& o);
    void printLine(size_t i, const JobOutcome& o) const;
    void notRunFrom(size_t i);
    int exitCode() const;
    void writeReports(int& exitCode);
    nlohmann::json statsJson() const;

    const Arguments& args_;
    const Clock::time_point start_ = Clock::now();
    std::vector<Job> jobs_;
    DeviceSession session_;
    std::vector<JobOutcome> outcomes_;
    bool reportEachJob_ = false;
};

std::vector<Job> Batch::collectRunnableJobs() const {
    std::vector<Job> jobs = collectJobs(args_);
    // A shard may hold no test of a small suite: it passes, and its results say so.
    if (jobs.empty() && args_.shard.empty()) throw InputError("no scene given");
    for (const auto& job : jobs)
        if (job.refused.empty() && job.output.empty() && args_.floatOutput.empty() && job.expected.empty())
            throw InputError(job.scene + ": no output file for this scene (give -o OUT.png after it)");
    return jobs;
}

int Batch::run() {
    const InterruptHandling interrupts;
    if (!args_.outDir.empty()) {
        std::error_code ec;
        fs::create_directories(args_.outDir, ec);
        if (ec) throw ioError("create the folder", args_.outDir, ec);
    }
    jobs_ = collectRunnableJobs();
    session_.options = contextOptionsFor(args_, jobs_);
    session_.validationEnabled = session_.options.validation;
    reportEachJob_ = jobs_.size() > 1 || !args_.expects.empty() || !args_.list.empty() || !args_.suite.empty() ||
                     !args_.update.empty() || !args_.junit.empty() || !args_.html.empty() || !args_.results.empty();
    runJobs();
    int code = exitCode();
    writeReports(code);
    if (reportEachJob_ || interruptSignal())
        std::cout << "obscura-render: " << summaryLine(outcomes_, exitCode(), interruptedBy()) << std::endl;
    if (!args_.update.empty()) std::cout << "obscura-render: " << updateSummary(args_, outcomes_) << std::endl;
    return interruptSignal() ? 128 + interruptSignal() : code;
}

void Batch::runJobs() {
    if (jobs_.empty()) return;
    // Job i's scene is read while the device starts (i = 0) or while job i - 1 renders.
    ScenePrefetch next(args_, jobs_[0]);
    for (size_t i = 0; i < jobs_.size(); ++i) {
        if (interruptSignal()) return notRunFrom(i);
        ScenePrefetch current = std::move(next);
        JobOutcome o = runJob(i, current, next);
        printLine(i, o);
        outcomes_.push_back(std::move(o));
    }
}

// The rest are not run: the reports list them as such.
void Batch::notRunFrom(size_t i) {
    for (size_t j = i; j < jobs_.size(); ++j) {
        JobOutcome skipped;
        skipped.job = jobs_[j];
        skipped.status = Status::NotRun;
        skipped.message = std::string("not run: the batch was interrupted by ") + signalName(interruptSignal());
        skipped.stats = {{"scene", jobs_[j].scene}, {"not_run", true}};
        outcomes_.push_back(std::move(skipped));
    }
}

JobOutcome Batch::runJob(size_t i, ScenePrefetch& current, ScenePrefetch& next) {
    const Job& job = jobs_[i];
    auto readNext = [&] {
        if (i + 1 < jobs_.size() && !next.started()) next = ScenePrefetch(args_, jobs_[i + 1]);
    };
    JobOutcome o;
    o.job = job;
    const auto start = Clock::now();
    try {
        renderAndCheck(job, current, readNext, o);
    } catch (const InputError& e) {
        o.status = Status::BadInput;
        o.message = e.what();
    } catch (const IoError& e) {
        o.status = Status::IoFailure; // the device is fine: the next scene uses it
        o.message = e.what();
    } catch (const DeviceError& e) {
        o.status = Status::DeviceFailure;
        o.message = e.what();
        session_.ctx.reset();
    } catch (const std::exception& e) {
        o.status = Status::DeviceFailure;
        o.message = e.what();
    }
    readNext(); // after a failed job too
    o.seconds = secondsSince(start);
    if (o.stats.is_null()) o.stats = {{"scene", job.scene}, {"error", o.message}, {"exit_code", o.exitCode()}};
    return o;
}

void Batch::renderAndCheck(const Job& job, ScenePrefetch& current, const std::function<void()>& readNext, JobOutcome& o) {
    if (!job.refused.empty()) throw InputError(job.refused);
    if (!job.skip.empty()) {
        o.status = Status::Skipped;
        o.message = job.skip;
        o.stats = {{"scene", job.scene}, {"skipped", job.skip}};
        return;
    }
    VulkanContext& ctx = session_.device();
    const LoadedScene loaded = current.take();
    readNext();
    createParentFolder(job.output);
    if (!args_.update.empty()) createParentFolder(job.expected);
    const uint32_t messagesBefore = ctx.validationMessageCount();
    RenderedJob rendered = renderJob(ctx, session_.compiler, args_, job, loaded);
    o.stats = std::move(rendered.stats);
    const uint32_t messages = ctx.validationMessageCount() - messagesBefore;
    session_.validationMessages += messages;
    if (messages) throw DeviceError(std::to_string(messages) + " validation message(s) while rendering " + job.scene);
    if (rendered.nonFiniteValues)
        throw DeviceError(job.scene + ": " + std::to_string(rendered.nonFiniteValues) + " NaN or Inf values in the float target");
    if (args_.floatOutput.empty()) checkExpectation(args_, session_.run, rendered.image, o);
}

void Batch::printLine(size_t i, const JobOutcome& o) const {
    // "[3/40 2.1s]": the scene's place in the batch and the time since the batch started.
    if (reportEachJob_)
        std::cout << "obscura-render: " << formatted("[%zu/%zu %.1fs] ", i + 1, jobs_.size(), secondsSince(start_)) << o.line()
                  << std::endl;
    else if (o.status == Status::BadInput)
        std::fprintf(stderr, "obscura-render: error: %s\n", o.message.c_str());
    else if (o.status == Status::DeviceFailure)
        std::fprintf(stderr, "obscura-render: device error: %s\n", o.message.c_str());
    else if (o.status == Status::IoFailure)
        std::fprintf(stderr, "obscura-render: I/O error: %s\n", o.message.c_str());
    // A line of its own that ctest's SKIP_REGULAR_EXPRESSION "^SKIP |\nSKIP " finds.
    if (o.status == Status::Skipped) std::cout << "SKIP " << o.job.name << ": " << o.message << std::endl;
}

int Batch::exitCode() const {
    const int code = worstExitCode(outcomes_);
    // An interrupted batch exits as the signal asks (130 for SIGINT, 143 for SIGTERM), whatever
    // its scenes gave.
    return interruptSignal() ? 128 + interruptSignal() : code;
}

void Batch::writeReports(int& exitCode) {
    RunResults results;
    results.context.suiteName = reportSuiteName(args_);
    results.context.device = session_.run.name;
    results.context.tolerance = parseTolerance(args_.settings.tolerance);
    results.context.seconds = secondsSince(start_);
    results.context.summary = summaryLine(outcomes_, exitCode, interruptedBy());
    results.toleranceSpec = args_.settings.tolerance;
    results.shard = args_.shard;
    results.interruptedBy = interruptedBy();
    results.outcomes = outcomes_;
    writeReportFiles(results, {args_.junit, args_.html, args_.results}, exitCode);
    if (!args_.stats.empty()) writeGuarded([&] { writeReportText(args_.stats, statsJson().dump(2) + "\n"); }, exitCode);
}

nlohmann::json Batch::statsJson() const {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    nlohmann::json stats;
    const double initMs = session_.initSeconds * 1000.0, totalMs = secondsSince(start_) * 1000.0;
    if (outcomes_.size() == 1) {
        stats = outcomes_[0].stats;
        stats["timings_ms"]["init"] = initMs;
        stats["timings_ms"]["total"] = totalMs;
    } else {
        stats["jobs"] = nlohmann::json::array();
        for (const auto& o : outcomes_) stats["jobs"].push_back(o.stats);
        stats["timings_ms"] = {{"init", initMs}, {"total", totalMs}};
    }
    stats["device"] = session_.run.name;
    stats["device_starts"] = session_.starts; // 1, plus one after each device error
    const VulkanCallCounts calls = vulkanCallCounts();
    stats["vulkan_calls"] = {{"allocations", calls.allocations}, {"submits", calls.submits}, {"waits", calls.waits}};
    stats["validation"] = {{"enabled", session_.validationEnabled}, {"messages", session_.validationMessages}};
    stats["peak_rss_bytes"] = int64_t(usage.ru_maxrss) * 1024;
    return stats;
}

} // namespace

int runBatch(const Arguments& args) { return Batch(args).run(); }

} // namespace obscura::render_tool
