#pragma once
// The error kinds the engine throws. Library code never exits; the front ends map
// these onto exit codes (InputError -> 1, DeviceError -> 3, IoError -> 5).
#include <filesystem>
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

// A file could not be written (or a folder created): a full disk, a file size limit, a
// folder that cannot be written, an output path that is a folder. The message names the
// path and the operating system's reason.
struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "cannot write PATH: No space left on device" (`what` as "write", "create the folder"; the
// reason from strerror(osError)).
IoError ioError(const std::string& what, const std::filesystem::path& path, int osError);
// The same with a std::error_code's message.
IoError ioError(const std::string& what, const std::filesystem::path& path, const std::error_code& error);

} // namespace obscura
