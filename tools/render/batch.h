#pragma once
// Runs every job in one process on one device. A job that fails (bad input, a device error,
// an image that differs) gets its own line and the rest still run; the result is the most
// severe exit code, after a summary line.
#include "options.h"

namespace obscura::render_tool {

int runBatch(const Arguments& args);

} // namespace obscura::render_tool
