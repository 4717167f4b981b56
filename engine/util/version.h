#pragma once
// What a program says for --version: the project's version (CMake's project()), the git revision
// it was built from (cmake/GitRevision.cmake, at build time) and the Vulkan device it would use.
#include <string>

namespace obscura {

const char* obscuraVersion(); // "0.1"
const char* gitRevision();    // "2226b56-dirty"; "unknown" when not built from a git checkout

// "obscura-render 0.1\ngit revision: 2226b56\n" followed by `deviceLines` (each line
// "Vulkan ...: ...", see VulkanContext::describeDevice), with no newline at the end.
std::string versionText(const std::string& program, const std::string& deviceLines);

} // namespace obscura
