#include "reports.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <unistd.h>

#include "util/formatted.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

// Text for XML and HTML: the five special characters escaped, other control characters
// (invalid in XML 1.0) dropped.
std::string escapeMarkup(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            if (c >= 0x20 || c == '\n' || c == '\t') out += char(c);
        }
    }
    return out;
}

namespace {

std::string escape(const std::string& text) { return escapeMarkup(text); }

std::string seconds(double s) { return formatted("%.3f", s); }

std::string timestampNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &utc);
    return buf;
}

std::string hostname() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "localhost";
    return buf;
}

} // namespace

namespace {

// "suite" for a top-level test, "suite.sub.folder" for sub/folder/box.gltf.
std::string classNameOf(const JobOutcome& o, const ReportContext& context) {
    std::string folder = fs::path(o.job.name).parent_path().generic_string();
    if (o.job.name.empty() || fs::path(o.job.name).is_absolute() || folder.empty()) return context.suiteName;
    for (char& c : folder)
        if (c == '/') c = '.';
    return context.suiteName + "." + folder;
}

std::string junitCase(const JobOutcome& o, const ReportContext& context) {
    std::string x = "  <testcase name=\"" + escape(o.job.name) + "\" classname=\"" + escape(classNameOf(o, context)) +
                    "\" time=\"" + seconds(o.seconds) + "\"";
    std::string details;
    if (!o.job.expected.empty()) details += "expected: " + o.job.expected + "\n";
    if (!o.job.output.empty()) details += "actual: " + o.job.output + "\n";
    if (!o.diff.empty()) details += "difference: " + o.diff + "\n";
    auto child = [&](const std::string& element, const std::string& type, const std::string& body) {
        return ">\n    <" + element + " type=\"" + type + "\" message=\"" + escape(o.message) + "\">" + escape(body) + "</" +
               element + ">\n  </testcase>\n";
    };
    switch (o.status) {
    case Status::Differs:
        return x + child("failure", "ImagesDiffer",
                         o.message + "\ntolerance: " + parseTolerance(o.job.settings.tolerance).describe() + "\n" + details);
    case Status::BadInput: return x + child("error", "BadInput", o.message + "\n" + details);
    case Status::IoFailure: return x + child("error", "IoError", o.message + "\n" + details);
    case Status::DeviceFailure: return x + child("error", "DeviceFailure", o.message + "\n" + details);
    // A scene an interrupted batch did not run is an error: it was not tested.
    case Status::NotRun: return x + child("error", "NotRun", o.message);
    // Jenkins' junit-4.xsd's <skipped> (text only); Ant's JUnit schema has none, so a suite
    // without skipped tests stays valid against both.
    case Status::Skipped: return x + ">\n    <skipped>" + escape(o.message) + "</skipped>\n  </testcase>\n";
    default: return x + "/>\n";
    }
}

} // namespace

std::string junitXml(const std::vector<JobOutcome>& outcomes, const ReportContext& context) {
    size_t failures = 0, errors = 0, skipped = 0;
    for (const auto& o : outcomes) {
        failures += o.status == Status::Differs;
        errors += o.status == Status::BadInput || o.status == Status::DeviceFailure || o.status == Status::IoFailure ||
                  o.status == Status::NotRun;
        skipped += o.status == Status::Skipped;
    }
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x += "<testsuite name=\"" + escape(context.suiteName) + "\" tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\"" +
         (skipped ? " skipped=\"" + std::to_string(skipped) + "\"" : std::string()) + " time=\"" + seconds(context.seconds) +
         "\" timestamp=\"" + timestampNow() + "\" hostname=\"" + escape(hostname()) + "\">\n";
    x += "  <properties>\n";
    x += "    <property name=\"tolerance\" value=\"" + escape(context.tolerance.describe()) + "\"/>\n";
    x += "    <property name=\"metric\" value=\"per channel |actual - expected| in 0..255 over RGBA: mean, share of pixels "
         "whose largest channel difference is above the threshold, PSNR\"/>\n";
    if (!context.device.empty()) x += "    <property name=\"device\" value=\"" + escape(context.device) + "\"/>\n";
    x += "  </properties>\n";
    for (const auto& o : outcomes) x += junitCase(o, context);
    std::string out;
    for (const auto& o : outcomes)
        if (o.status != Status::NotRun) out += o.line() + "\n";
    out += context.summary + "\n";
    x += "  <system-out>" + escape(out) + "</system-out>\n";
    x += "  <system-err></system-err>\n";
    x += "</testsuite>\n";
    return x;
}

} // namespace obscura::render_tool
