#include "expectation.h"

#include <filesystem>
#include <optional>

#include "image/image_compare.h"
#include "util/error.h"

namespace obscura::render_tool {

namespace fs = std::filesystem;

namespace {

void writeExpected(const Rgba8Image& image, const PngText& provenance, const std::optional<CompareResult>& before, bool existed,
                   JobOutcome& o) {
    writePng(o.job.expected, image, provenance);
    o.status = Status::Updated;
    o.written = !existed ? "new" : before && before->passed ? "same" : "changed";
    o.message = "wrote " + o.job.expected + " (" + o.written + ")";
    if (nonBackgroundShare(image) < 0.01) o.message += " (warning: the image is one flat colour; look at it)";
}

void reportComparison(const CompareResult& r, const CompareTolerance& tolerance, JobOutcome& o) {
    const Job& job = o.job;
    if (r.passed) {
        o.status = Status::Passed;
        o.message = r.describe();
        if (!job.knownFailure.empty())
            o.message += " (marked as a known failure, \"" + job.knownFailure + "\", but it passes: remove the mark)";
    } else if (!job.knownFailure.empty()) {
        o.status = Status::KnownFailure;
        o.message = "known failure (" + job.knownFailure + "): " + r.explain(tolerance);
    } else {
        o.status = Status::Differs;
        o.message = r.explain(tolerance);
    }
}

} // namespace

void checkExpectation(const Arguments& args, const RunDevice& device, const Rgba8Image& image, JobOutcome& o) {
    const Job& job = o.job;
    if (job.expected.empty()) return;
    const PngText provenance = provenanceOf(job, image.width, image.height, device);
    std::error_code ec;
    const bool exists = fs::exists(job.expected, ec);
    if (args.update == "all" || (args.update == "missing" && !exists)) {
        std::optional<CompareResult> before;
        if (exists) before = compareImages(image, readPng(job.expected), parseTolerance(job.settings.tolerance));
        writeExpected(image, provenance, before, exists, o);
        return;
    }
    if (!exists)
        throw InputError(job.expected + ": no expected image (--update=missing renders and writes it; look at it before "
                                        "committing)");
    const CompareTolerance tolerance = parseTolerance(job.settings.tolerance);
    const Rgba8Image expected = readPng(job.expected);
    const CompareResult r = compareImages(image, expected, tolerance);
    o.comparison = r;
    o.warning = provenanceDifferences(readPngText(job.expected), provenance);
    if (!job.output.empty()) {
        o.diff = diffPathFor(job.output);
        writePng(o.diff, diffImage(image, expected));
    }
    if (args.update == "changed" && !r.passed && job.knownFailure.empty()) {
        writeExpected(image, provenance, r, true, o);
        return;
    }
    reportComparison(r, tolerance, o);
}

} // namespace obscura::render_tool
