#pragma once
// What became of one job: rendered, compared with its expected image, or refused.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/image_compare.h"
#include "jobs.h"

namespace obscura::render_tool {

enum class Status {
    Rendered,      // no expected image given
    Passed,        // matches its expected image
    Updated,       // --update wrote the expected image
    Differs,       // exit code 4
    BadInput,      // exit code 1
    DeviceFailure, // exit code 3 (Vulkan error, validation message, NaN/Inf in the float target)
    IoFailure,     // exit code 5 (an output could not be written)
    NotRun,        // the batch was interrupted before it (SIGINT, SIGTERM)
    Skipped,       // a suite test marked skip (not rendered)
    KnownFailure,  // differs, and the suite marks it as a known failure (exit code 0)
};

struct JobOutcome {
    Job job;
    Status status = Status::Rendered;
    std::string message; // the figures, or what went wrong
    std::optional<CompareResult> comparison;
    std::string diff;    // the difference image written beside the output
    std::string written; // --update: "new", "changed" or "same" (the expected image written); empty: none
    std::string warning; // the expected image was made with other settings or on another device: which
    double seconds = 0;
    nlohmann::json stats;

    int exitCode() const;
    bool failed() const {
        return status == Status::Differs || status == Status::BadInput || status == Status::DeviceFailure ||
               status == Status::IoFailure;
    }
    // "PASS", "FAIL", "ERROR", "UPDATED", "OK", "SKIP", "XFAIL", "NOT-RUN"
    const char* word() const;
    // One line for the terminal: "PASS scenes/a.gltf: mean 0.010/255, ..."
    std::string line() const;
};

// "passed", "differs", "known-failure", "bad-input", "device-failure", "io-failure", "updated",
// "rendered", "skipped", "not-run": the names of the results file (results.h).
const char* statusName(Status status);
// The status of a name statusName gives; throws InputError for any other.
Status statusFromName(const std::string& name);

// "3 scenes: 2 passed, 1 differ; exit code 4" (and "(interrupted by SIGINT)" when
// `interruptedBy` names a signal).
std::string summaryLine(const std::vector<JobOutcome>& outcomes, int exitCode, const std::string& interruptedBy = "");
// The most severe exit code of the outcomes (options.h worseExitCode).
int worstExitCode(const std::vector<JobOutcome>& outcomes);

} // namespace obscura::render_tool
