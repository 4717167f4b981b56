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

namespace {

// Text for XML and HTML: the five special characters escaped, other control characters
// (invalid in XML 1.0) dropped.
std::string escape(const std::string& text) {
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

// A relative URL from the page's folder to the file, each byte outside the unreserved set
// percent-encoded.
std::string linkTo(const std::string& file, const std::string& htmlFolder) {
    std::error_code ec;
    fs::path target = fs::weakly_canonical(fs::absolute(file), ec);
    fs::path base = fs::weakly_canonical(fs::absolute(htmlFolder.empty() ? "." : htmlFolder), ec);
    fs::path rel = target.lexically_relative(base);
    const std::string path = rel.empty() ? target.string() : rel.generic_string();
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
            out += char(c);
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

int severity(const JobOutcome& o) {
    switch (o.status) {
    case Status::DeviceFailure: return 0;
    case Status::IoFailure: return 0;
    case Status::BadInput: return 1;
    case Status::Differs: return 2;
    case Status::KnownFailure: return 3;
    case Status::NotRun: return 4;
    case Status::Updated: return 4;
    case Status::Skipped: return 4;
    case Status::Rendered: return 5;
    case Status::Passed: return 6;
    }
    return 0;
}

std::string imageCell(const std::string& file, const std::string& htmlFolder, const char* what) {
    std::error_code ec;
    if (file.empty() || !fs::exists(file, ec)) return "<td class=\"none\">no " + std::string(what) + " image</td>";
    const std::string href = linkTo(file, htmlFolder);
    return "<td><a href=\"" + escape(href) + "\"><img src=\"" + escape(href) + "\" alt=\"" + what + ": " + escape(file) +
           "\" loading=\"lazy\"></a><div class=\"path\">" + escape(file) + "</div></td>";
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

std::string htmlReport(const std::vector<JobOutcome>& outcomes, const ReportContext& context, const std::string& htmlFolder) {
    std::vector<const JobOutcome*> rows;
    for (const auto& o : outcomes) rows.push_back(&o);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const JobOutcome* a, const JobOutcome* b) { return severity(*a) < severity(*b); });

    std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(context.suiteName) +
                    ": " + escape(context.summary) +
                    "</title>\n<style>\n"
                    "body { font-family: sans-serif; margin: 1.5em; color: #222; }\n"
                    "h1 { font-size: 1.3em; } .summary { font-size: 1.1em; margin-bottom: 0.3em; }\n"
                    "table { border-collapse: collapse; } th, td { border: 1px solid #ccc; padding: 6px; vertical-align: top; }\n"
                    "th { background: #f0f0f0; text-align: left; }\n"
                    "td img { width: 256px; max-width: 30vw; image-rendering: pixelated; display: block; background: #888; }\n"
                    "td.none { width: 256px; color: #888; text-align: center; vertical-align: middle; }\n"
                    ".path { font-size: 0.75em; color: #666; word-break: break-all; max-width: 256px; }\n"
                    ".status { font-weight: bold; padding: 2px 6px; border-radius: 3px; color: white; }\n"
                    ".FAIL { background: #c62828; } .ERROR { background: #6a1b9a; } .PASS { background: #2e7d32; }\n"
                    ".UPDATED { background: #1565c0; } .OK { background: #555; } .NOT-RUN { background: #999; }\n"
                    "tr.failed td.scene { background: #fff3f3; } td.scene { max-width: 22em; }\n"
                    ".message { font-family: monospace; font-size: 0.85em; white-space: pre-wrap; margin-top: 0.5em; }\n"
                    "</style>\n</head>\n<body>\n";
    h += "<h1>" + escape(context.suiteName) + " render tests</h1>\n";
    h += "<div class=\"summary\">" + escape(context.summary) + "</div>\n";
    h += "<p>Tolerance: " + escape(context.tolerance.describe()) +
         ". Metric: per channel |actual - expected| in 0..255 over RGBA; the difference image shows it 8x.";
    if (!context.device.empty()) h += " Device: " + escape(context.device) + ".";
    h += "</p>\n<table>\n<tr><th>scene</th><th>expected</th><th>actual</th><th>difference (x8)</th></tr>\n";
    for (const JobOutcome* o : rows) {
        h += std::string("<tr") + (o->failed() ? " class=\"failed\"" : "") + "><td class=\"scene\"><span class=\"status " +
             o->word() + "\">" + o->word() + "</span> " + escape(o->job.name);
        if (!o->message.empty()) h += "<div class=\"message\">" + escape(o->message) + "</div>";
        h += "</td>" + imageCell(o->job.expected, htmlFolder, "expected") + imageCell(o->job.output, htmlFolder, "actual") +
             imageCell(o->diff, htmlFolder, "difference") + "</tr>\n";
    }
    h += "</table>\n</body>\n</html>\n";
    return h;
}

} // namespace obscura::render_tool
