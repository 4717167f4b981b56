#pragma once
// What an expected image knows of how it was made: PNG tEXt chunks "Obscura width", "Obscura
// height", "Obscura camera", "Obscura samples", "Obscura color", "Obscura lighting", "Obscura tone
// map", "Obscura background" (the render settings), "Obscura device", "Obscura driver" (name,
// information and version), "Obscura version", "Obscura git revision", and the standard
// "Software". --update writes them; a comparison reads them and warns, naming each difference,
// when the golden was made with other settings or on another device or driver (the version and
// revision are recorded, not compared: a new release must not warn on every golden).
#include <string>

#include "image/png_encoder.h"
#include "jobs.h"

namespace obscura::render_tool {

struct RunDevice {
    std::string name;   // VulkanContext::deviceName
    std::string driver; // VulkanContext::driverDescription
};

PngText provenanceOf(const Job& job, uint32_t width, uint32_t height, const RunDevice& device);

// "device llvmpipe (LLVM 15.0.6, 256 bits) here, NVIDIA ... in the golden; width 64 here, 40 in
// the golden", or "" when every compared chunk agrees (or the golden records none).
std::string provenanceDifferences(const PngText& golden, const PngText& now);

} // namespace obscura::render_tool
