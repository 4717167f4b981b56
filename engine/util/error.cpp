#include "util/error.h"

#include <cstring>

namespace obscura {

IoError ioError(const std::string& what, const std::filesystem::path& path, int osError) {
    return IoError("cannot " + what + " " + path.string() + ": " + std::strerror(osError));
}

IoError ioError(const std::string& what, const std::filesystem::path& path, const std::error_code& error) {
    return IoError("cannot " + what + " " + path.string() + ": " + error.message());
}

} // namespace obscura
