#pragma once
// The HTML report: one row per scene, failures first (errors, then differences, then known
// failures), each with its status, figures and any provenance warning, then the expected, the
// actual and the difference image side by side. For a scene that differs, the difference is
// shown in context (image_compare.h contextDiffImage: the expected image faded under the pixels
// that differ), with a link to the plain |actual - expected| x 8 image.
//
// Self-contained: every image the page shows is copied into a folder beside it, PAGE-images/
// (emptied first), and linked relatively, so the page and that folder can be moved or downloaded
// as a CI artifact together.
#include <string>
#include <vector>

#include "outcome.h"
#include "reports.h"

namespace obscura::render_tool {

// --html's value: a page (FILE.html), or a folder (an existing one, or a path not ending in
// .html or .htm) that gets FOLDER/index.html.
std::string htmlPagePath(const std::string& htmlOption);

// Writes the page and its images. Throws IoError naming the file that could not be written.
void writeHtmlReport(const std::vector<JobOutcome>& outcomes, const ReportContext& context, const std::string& page);

} // namespace obscura::render_tool
