#pragma once
// The error kinds the engine throws. Library code never exits; the front ends map
// these onto exit codes (InputError -> 1, DeviceError -> 3).
#include <stdexcept>
#include <string>

namespace obscura {

// Bad scene, bad file, bad field: the message names the file, the JSON path or object
// index, and what was expected.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The device or a Vulkan call failed (including out-of-memory and device loss).
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace obscura
