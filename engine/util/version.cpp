#include "util/version.h"

#include "git_revision.h"

namespace obscura {

const char* obscuraVersion() { return OBSCURA_VERSION; }

const char* gitRevision() { return OBSCURA_GIT_REVISION; }

std::string versionText(const std::string& program, const std::string& deviceLines) {
    std::string text = program + " " + obscuraVersion() + "\ngit revision: " + gitRevision() + "\n" + deviceLines;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
}

} // namespace obscura
