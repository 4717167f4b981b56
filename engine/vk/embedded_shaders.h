#pragma once
// The GLSL sources of shaders/, embedded at build time (cmake/EmbedShaders.cmake).
#include <map>
#include <string>

namespace obscura {
const std::map<std::string, std::string>& embeddedShaders();
}
