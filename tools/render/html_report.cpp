#include "html_report.h"

#include <algorithm>
#include <filesystem>

#include "image/image_compare.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/formatted.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

namespace {

int severity(const JobOutcome& o) {
    switch (o.status) {
    case Status::DeviceFailure:
    case Status::IoFailure: return 0;
    case Status::BadInput: return 1;
    case Status::Differs: return 2;
    case Status::KnownFailure: return 3;
    case Status::NotRun:
    case Status::Updated:
    case Status::Skipped: return 4;
    case Status::Rendered: return 5;
    case Status::Passed: return 6;
    }
    return 0;
}

// A file-name-safe form of a test name: "sub/box.gltf" -> "sub_box.gltf".
std::string slugOf(const std::string& name) {
    std::string slug;
    for (unsigned char c : name) slug += (std::isalnum(c) || c == '.' || c == '-') ? char(c) : '_';
    if (slug.size() > 80) slug = slug.substr(slug.size() - 80);
    return slug;
}

std::string percentEncoded(const std::string& path) {
    std::string out;
    for (unsigned char c : path)
        out += (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') ? std::string(1, char(c))
                                                                                             : formatted("%%%02X", c);
    return out;
}

// Copies the report's images into its folder and names them for the page.
class ImageFolder {
public:
    ImageFolder(const fs::path& page) : folder_(page.parent_path() / (page.stem().string() + "-images")) {
        std::error_code ec;
        fs::remove_all(folder_, ec);
        fs::create_directories(folder_, ec);
        if (ec) throw ioError("create the folder", folder_.string(), ec);
    }
    // The link (relative to the page) of a copy of `file`, or "" when there is no such file.
    std::string copy(const std::string& file, const std::string& name) const {
        std::error_code ec;
        if (file.empty() || !fs::is_regular_file(file, ec)) return "";
        fs::copy_file(file, folder_ / name, fs::copy_options::overwrite_existing, ec);
        if (ec) throw ioError("copy " + file + " into the report as", (folder_ / name).string(), ec);
        return link(name);
    }
    std::string write(const Rgba8Image& image, const std::string& name) const {
        writePng(folder_ / name, image);
        return link(name);
    }

private:
    std::string link(const std::string& name) const { return percentEncoded(folder_.filename().string() + "/" + name); }
    fs::path folder_;
};

std::string imageCell(const std::string& link, const std::string& shownPath, const char* what, const std::string& extra = "") {
    if (link.empty()) return "<td class=\"none\">no " + std::string(what) + " image</td>";
    const std::string href = escapeMarkup(link);
    return "<td><a href=\"" + href + "\"><img src=\"" + href + "\" alt=\"" + what + ": " + escapeMarkup(shownPath) +
           "\" loading=\"lazy\"></a><div class=\"path\">" + escapeMarkup(shownPath) + "</div>" + extra + "</td>";
}

// The difference column: in context where the scene differs (both images readable, one size),
// else the plain difference image.
std::string differenceCell(const JobOutcome& o, const ImageFolder& images, const std::string& prefix) {
    const std::string plain = images.copy(o.diff, prefix + ".diff.png");
    std::error_code ec;
    const bool differs = o.status == Status::Differs || o.status == Status::KnownFailure;
    if (!differs || plain.empty() || !fs::exists(o.job.expected, ec) || !fs::exists(o.job.output, ec))
        return imageCell(plain, o.diff, "difference");
    const Rgba8Image actual = readPng(o.job.output), expected = readPng(o.job.expected);
    if (actual.width != expected.width || actual.height != expected.height) return imageCell(plain, o.diff, "difference");
    const int threshold = parseTolerance(o.job.settings.tolerance).pixelThreshold;
    const std::string context = images.write(contextDiffImage(actual, expected, threshold), prefix + ".context.png");
    return imageCell(context, o.diff, "difference",
                     "<div class=\"path\"><a href=\"" + escapeMarkup(plain) + "\">|actual - expected| x 8</a></div>");
}

std::string row(const JobOutcome& o, const ImageFolder& images, size_t index) {
    const std::string prefix = formatted("%04zu-", index) + slugOf(o.job.name);
    std::string h = std::string("<tr") + (o.failed() ? " class=\"failed\"" : "") + "><td class=\"scene\"><span class=\"status " +
                    o.word() + "\">" + o.word() + "</span> " + escapeMarkup(o.job.name);
    if (!o.message.empty()) h += "<div class=\"message\">" + escapeMarkup(o.message) + "</div>";
    if (!o.warning.empty()) h += "<div class=\"warning\">warning: " + escapeMarkup(o.warning) + "</div>";
    h += "</td>" + imageCell(images.copy(o.job.expected, prefix + ".expected.png"), o.job.expected, "expected") +
         imageCell(images.copy(o.job.output, prefix + ".actual.png"), o.job.output, "actual") +
         differenceCell(o, images, prefix) + "</tr>\n";
    return h;
}

const char* const kStyle = "body { font-family: sans-serif; margin: 1.5em; color: #222; }\n"
                           "h1 { font-size: 1.3em; } .summary { font-size: 1.1em; margin-bottom: 0.3em; }\n"
                           "table { border-collapse: collapse; } th, td { border: 1px solid #ccc; padding: 6px; "
                           "vertical-align: top; }\n"
                           "th { background: #f0f0f0; text-align: left; }\n"
                           "td img { width: 256px; max-width: 30vw; image-rendering: pixelated; display: block; "
                           "background: #888; }\n"
                           "td.none { width: 256px; color: #888; text-align: center; vertical-align: middle; }\n"
                           ".path { font-size: 0.75em; color: #666; word-break: break-all; max-width: 256px; }\n"
                           ".status { font-weight: bold; padding: 2px 6px; border-radius: 3px; color: white; }\n"
                           ".FAIL { background: #c62828; } .ERROR { background: #6a1b9a; } .PASS { background: #2e7d32; }\n"
                           ".UPDATED { background: #1565c0; } .OK { background: #555; } .NOT-RUN { background: #999; }\n"
                           ".SKIP { background: #999; } .XFAIL { background: #ef6c00; }\n"
                           "tr.failed td.scene { background: #fff3f3; } td.scene { max-width: 22em; }\n"
                           ".message { font-family: monospace; font-size: 0.85em; white-space: pre-wrap; margin-top: 0.5em; }\n"
                           ".warning { font-size: 0.85em; color: #b26a00; margin-top: 0.5em; }\n";

} // namespace

std::string htmlPagePath(const std::string& htmlOption) {
    const fs::path path(htmlOption);
    const std::string ext = path.extension().string();
    std::error_code ec;
    if (fs::is_directory(path, ec) || (ext != ".html" && ext != ".htm")) return (path / "index.html").string();
    return htmlOption;
}

void writeHtmlReport(const std::vector<JobOutcome>& outcomes, const ReportContext& context, const std::string& page) {
    std::vector<const JobOutcome*> rows;
    for (const auto& o : outcomes) rows.push_back(&o);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const JobOutcome* a, const JobOutcome* b) { return severity(*a) < severity(*b); });
    std::error_code ec;
    if (fs::path(page).has_parent_path()) fs::create_directories(fs::path(page).parent_path(), ec);
    const ImageFolder images{fs::path(page)};
    std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    escapeMarkup(context.suiteName) + ": " + escapeMarkup(context.summary) + "</title>\n<style>\n" + kStyle +
                    "</style>\n</head>\n<body>\n";
    h += "<h1>" + escapeMarkup(context.suiteName) + " render tests</h1>\n";
    h += "<div class=\"summary\">" + escapeMarkup(context.summary) + "</div>\n";
    h += "<p>Tolerance: " + escapeMarkup(context.tolerance.describe()) +
         " (a scene's own where its suite manifest sets one). Metric: per channel |actual - expected| in 0..255 over RGBA. "
         "The difference column shows the expected image faded, with the pixels that differ in red (above the "
         "threshold) or amber (below it).";
    if (!context.device.empty()) h += " Device: " + escapeMarkup(context.device) + ".";
    h += "</p>\n<table>\n<tr><th>scene</th><th>expected</th><th>actual</th><th>difference</th></tr>\n";
    for (size_t i = 0; i < rows.size(); ++i) h += row(*rows[i], images, i);
    h += "</table>\n</body>\n</html>\n";
    writeTextFile(page, h);
}

} // namespace obscura::render_tool
