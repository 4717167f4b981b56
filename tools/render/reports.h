#pragma once
// Reports a CI system reads: JUnit XML (one test case per scene, the figures in the failure
// message, every scene's line in the suite's system-out) and an HTML page (expected, actual
// and difference side by side, one row per scene, failures first). Both are written whole or
// not at all.
#include <string>
#include <vector>

#include "image/image_compare.h"
#include "outcome.h"

namespace obscura::render_tool {

struct ReportContext {
    std::string suiteName = "obscura-render";
    std::string device;
    CompareTolerance tolerance;
    double seconds = 0;
    std::string summary;
};

// Valid against the Apache Ant JUnit schema and Jenkins' junit-4.xsd: a <testsuite> root with
// the attributes both require.
std::string junitXml(const std::vector<JobOutcome>& outcomes, const ReportContext& context);
// Image links are relative to the page's own folder (htmlFolder).
std::string htmlReport(const std::vector<JobOutcome>& outcomes, const ReportContext& context, const std::string& htmlFolder);

} // namespace obscura::render_tool
