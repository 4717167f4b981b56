#pragma once
// obscura-render's options (CLI11) and the checks of their combinations.
#include <string>

#include <CLI/CLI.hpp>

#include "options.h"

namespace obscura::render_tool {

// Adds every option of a render run to `app`, each writing into `args`.
void addOptions(CLI::App& app, Arguments& args);
// What is wrong with the combination of options given ("each SCENE needs its -o OUT.png ..."),
// or an empty string.
std::string usageProblem(const Arguments& args);

extern const char* const kHelpFooter;

} // namespace obscura::render_tool
