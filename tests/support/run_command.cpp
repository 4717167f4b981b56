#include "support/run_command.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

namespace obscura::test {

CommandResult runCommand(const std::string& commandLine) {
    CommandResult r;
    FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

std::string binary(const std::string& name) {
    const char* dir = std::getenv("OBSCURA_BIN_DIR");
    return std::string(dir ? dir : OBSCURA_BUILD_DIR "/bin") + "/" + name;
}

} // namespace obscura::test
