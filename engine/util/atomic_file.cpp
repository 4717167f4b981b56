#include "util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace obscura {

namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& file) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path tmp = file;
    tmp.replace_filename("." + file.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    return tmp;
}

} // namespace

void writeFileAtomically(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& write) {
    const std::filesystem::path tmp = temporaryBeside(file);
    try {
        write(tmp);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw std::runtime_error("cannot write " + file.string() + " (rename from its temporary file: " + reason + ")");
    }
}

void writeTextFile(const std::filesystem::path& file, const std::string& text) {
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + file.string() + " (" + std::strerror(errno) + ")");
        out << text;
        out.close();
        if (!out) throw std::runtime_error("cannot write " + file.string() + " (write failed)");
    });
}

} // namespace obscura
