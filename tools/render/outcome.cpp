#include "outcome.h"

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

} // namespace obscura::render_tool
