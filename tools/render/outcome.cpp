#include "outcome.h"

#include "util/error.h"

namespace obscura::render_tool {

int worseExitCode(int a, int b) {
    auto rank = [](int code) {
        switch (code) {
        case kSuccess: return 0;
        case kImagesDiffer: return 1;
        case kBadInput: return 2;
        case kUsage: return 3;
        case kIoFailure: return 4;
        default: return 5; // kDeviceFailure and anything unexpected
        }
    };
    return rank(a) >= rank(b) ? a : b;
}

int JobOutcome::exitCode() const {
    switch (status) {
    case Status::Rendered:
    case Status::Passed:
    case Status::Updated:
    case Status::NotRun:
    case Status::Skipped:
    case Status::KnownFailure: return kSuccess;
    case Status::Differs: return kImagesDiffer;
    case Status::BadInput: return kBadInput;
    case Status::DeviceFailure: return kDeviceFailure;
    case Status::IoFailure: return kIoFailure;
    }
    return kDeviceFailure;
}

const char* JobOutcome::word() const {
    switch (status) {
    case Status::Rendered: return "OK";
    case Status::Passed: return "PASS";
    case Status::Updated: return "UPDATED";
    case Status::NotRun: return "NOT-RUN";
    case Status::Skipped: return "SKIP";
    case Status::KnownFailure: return "XFAIL";
    case Status::Differs: return "FAIL";
    case Status::BadInput:
    case Status::DeviceFailure:
    case Status::IoFailure: return "ERROR";
    }
    return "ERROR";
}

std::string JobOutcome::line() const {
    std::string s = std::string(word()) + " " + job.name;
    if (!message.empty()) s += ": " + message;
    if (status == Status::BadInput) s += " (bad input, exit 1)";
    if (status == Status::DeviceFailure) s += " (device, exit 3)";
    if (status == Status::IoFailure) s += " (I/O, exit 5)";
    if ((status == Status::Differs || status == Status::KnownFailure) && !diff.empty()) s += "; difference image " + diff;
    if (!warning.empty()) s += "; warning: " + warning;
    return s;
}

namespace {

constexpr Status kStatuses[] = {Status::Rendered,      Status::Passed,    Status::Updated, Status::Differs, Status::BadInput,
                                Status::DeviceFailure, Status::IoFailure, Status::NotRun,  Status::Skipped, Status::KnownFailure};

} // namespace

const char* statusName(Status status) {
    switch (status) {
    case Status::Rendered: return "rendered";
    case Status::Passed: return "passed";
    case Status::Updated: return "updated";
    case Status::Differs: return "differs";
    case Status::BadInput: return "bad-input";
    case Status::DeviceFailure: return "device-failure";
    case Status::IoFailure: return "io-failure";
    case Status::NotRun: return "not-run";
    case Status::Skipped: return "skipped";
    case Status::KnownFailure: return "known-failure";
    }
    return "device-failure";
}

Status statusFromName(const std::string& name) {
    for (Status s : kStatuses)
        if (name == statusName(s)) return s;
    throw InputError("unknown test status \"" + name + "\"");
}

std::string summaryLine(const std::vector<JobOutcome>& outcomes, int exitCode, const std::string& interruptedBy) {
    std::string s = std::to_string(outcomes.size()) + (outcomes.size() == 1 ? " scene: " : " scenes: ");
    const std::pair<Status, const char*> parts[] = {{Status::Passed, "passed"},
                                                    {Status::Differs, "differ"},
                                                    {Status::KnownFailure, "known failure"},
                                                    {Status::BadInput, "bad input"},
                                                    {Status::DeviceFailure, "device error"},
                                                    {Status::IoFailure, "I/O error"},
                                                    {Status::Updated, "updated"},
                                                    {Status::Rendered, "rendered"},
                                                    {Status::Skipped, "skipped"},
                                                    {Status::NotRun, "not run"}};
    bool first = true;
    for (const auto& [status, what] : parts) {
        size_t count = 0;
        for (const auto& o : outcomes) count += o.status == status;
        if (!count) continue;
        s += (first ? "" : ", ") + std::to_string(count) + " " + what;
        first = false;
    }
    if (first) s += "none in this run";
    if (!interruptedBy.empty()) s += " (interrupted by " + interruptedBy + ")";
    return s + "; exit code " + std::to_string(exitCode);
}

int worstExitCode(const std::vector<JobOutcome>& outcomes) {
    int code = kSuccess;
    for (const auto& o : outcomes) code = worseExitCode(code, o.exitCode());
    return code;
}

} // namespace obscura::render_tool
