#pragma once
// Writes the reports a run asks for (--junit, --html, --results) from its results; a batch and
// `obscura-render merge-reports` both end here. A report that cannot be written is told on
// stderr and makes the exit code at least 5 (I/O); the others are still written.
#include <functional>
#include <string>

#include "results.h"

namespace obscura::render_tool {

struct ReportFiles {
    std::string junit, html, results;
};

void writeReportFiles(const RunResults& results, const ReportFiles& files, int& exitCode);

// Runs `write`; what it throws is told on stderr and raises exitCode (5 for an IoError).
void writeGuarded(const std::function<void()>& write, int& exitCode);

// Writes `text` to `file` (its folder created) whole or not at all.
void writeReportText(const std::string& file, const std::string& text);

} // namespace obscura::render_tool
