#pragma once
// Runs a command line through /bin/sh and captures its exit code and combined output.
#include <string>

namespace obscura::test {

struct CommandResult {
    int exitCode = -1;
    std::string output;
};

CommandResult runCommand(const std::string& commandLine);
// Path of a built binary (build/bin/NAME).
std::string binary(const std::string& name);

} // namespace obscura::test
