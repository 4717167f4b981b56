#pragma once
// A rendered image against its job's expected image: compared (a known failure's difference is
// reported, not failed), or written by --update (=all: every one; =missing: only where none
// exists; =changed: only where the image differs, known failures left alone).
#include "image/image_io.h"
#include "options.h"
#include "outcome.h"
#include "provenance.h"

namespace obscura::render_tool {

// Sets o.status, o.message, o.comparison, o.diff, o.written and o.warning (provenance.h: the
// expected image was made otherwise). An expected image is written with its provenance chunks.
// Throws InputError when the expected image is missing and not to be written.
void checkExpectation(const Arguments& args, const RunDevice& device, const Rgba8Image& image, JobOutcome& o);

} // namespace obscura::render_tool
