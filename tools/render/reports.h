#pragma once
// The JUnit XML report a CI system reads: one test case per scene, the figures in the failure
// message, every scene's line in the suite's system-out (the HTML page: html_report.h).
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
// XML and HTML text: & < > " ' escaped, control characters other than tab and newline dropped.
std::string escapeMarkup(const std::string& text);

} // namespace obscura::render_tool
