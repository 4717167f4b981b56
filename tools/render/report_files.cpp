#include "report_files.h"

#include <cstdio>
#include <filesystem>
#include <functional>

#include "html_report.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

void writeGuarded(const std::function<void()>& write, int& exitCode) {
    try {
        write();
    } catch (const IoError& e) {
        std::fprintf(stderr, "obscura-render: I/O error: %s\n", e.what());
        exitCode = worseExitCode(exitCode, kIoFailure);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-render: error: %s\n", e.what());
        exitCode = worseExitCode(exitCode, kDeviceFailure);
    }
}

void writeReportText(const std::string& file, const std::string& text) {
    const fs::path parent = fs::path(file).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
    writeTextFile(file, text);
}

void writeReportFiles(const RunResults& results, const ReportFiles& files, int& exitCode) {
    if (!files.junit.empty())
        writeGuarded([&] { writeReportText(files.junit, junitXml(results.outcomes, results.context)); }, exitCode);
    if (!files.html.empty())
        writeGuarded([&] { writeHtmlReport(results.outcomes, results.context, htmlPagePath(files.html)); }, exitCode);
    if (!files.results.empty())
        writeGuarded([&] { writeReportText(files.results, resultsJson(results, files.results).dump(2) + "\n"); }, exitCode);
}

} // namespace obscura::render_tool
