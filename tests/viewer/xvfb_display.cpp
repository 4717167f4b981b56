#include "xvfb_display.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace obscura::test {

XvfbDisplay::XvfbDisplay(const std::string& framebufferDir, const std::vector<std::string>& serverArguments)
    : framebufferDir_(framebufferDir) {
    int fds[2];
    if (pipe(fds) != 0) {
        error_ = std::string("pipe: ") + std::strerror(errno);
        return;
    }
    pid_ = fork();
    if (pid_ < 0) {
        error_ = std::string("fork: ") + std::strerror(errno);
        close(fds[0]);
        close(fds[1]);
        return;
    }
    if (pid_ == 0) {
        close(fds[0]);
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, STDOUT_FILENO);
            dup2(null, STDERR_FILENO);
        }
        const std::string fd = std::to_string(fds[1]);
        std::vector<const char*> args = {"Xvfb",         "-displayfd", fd.c_str(), "-screen", "0",
                                         "1280x1024x24", "-nolisten",  "tcp",      "-noreset"};
        if (!framebufferDir.empty()) {
            args.push_back("-fbdir");
            args.push_back(framebufferDir.c_str());
        }
        for (const std::string& a : serverArguments) args.push_back(a.c_str());
        args.push_back(nullptr);
        execvp("Xvfb", const_cast<char* const*>(args.data()));
        _exit(127);
    }
    close(fds[1]);
    // Xvfb writes the display number and a newline once it accepts connections.
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    while (poll(&p, 1, 15000) > 0) {
        char c;
        if (read(fds[0], &c, 1) != 1) break;
        if (c == '\n') break;
        number += c;
    }
    close(fds[0]);
    if (number.empty()) {
        int status = 0;
        const bool exited = waitpid(pid_, &status, WNOHANG) == pid_;
        error_ = exited ? (WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "Xvfb is not installed (Debian package xvfb)"
                                                                           : "Xvfb exited without opening a display")
                        : "Xvfb did not report a display within 15 s";
        if (!exited) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        pid_ = -1;
        return;
    }
    display_ = ":" + number;
}

// The XWD file format (X11 XWDFile.h): a header of big-endian 32-bit fields, the window
// name, ncolors 12-byte colour entries, then the pixels row by row.
Rgba8Image XvfbDisplay::screen() const {
    Rgba8Image out;
    if (framebufferDir_.empty()) return out;
    std::ifstream in(framebufferDir_ + "/Xvfb_screen0", std::ios::binary);
    const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto field = [&](size_t i) -> uint32_t {
        const size_t o = i * 4;
        if (o + 4 > file.size()) return 0;
        return uint32_t(file[o]) << 24 | uint32_t(file[o + 1]) << 16 | uint32_t(file[o + 2]) << 8 | uint32_t(file[o + 3]);
    };
    const uint32_t headerSize = field(0), width = field(4), height = field(5), byteOrder = field(7), bitsPerPixel = field(11),
                   bytesPerLine = field(12), ncolors = field(19);
    if (field(1) != 7 || bitsPerPixel != 32 || byteOrder != 0) return out; // 24-bit TrueColor in LSB-first order
    const size_t pixels = size_t(headerSize) + size_t(ncolors) * 12;
    if (pixels + size_t(bytesPerLine) * height > file.size()) return out;
    out.width = width;
    out.height = height;
    out.pixels.resize(size_t(width) * height * 4);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const unsigned char* p = &file[pixels + size_t(y) * bytesPerLine + size_t(x) * 4]; // B G R X
            unsigned char* q = &out.pixels[(size_t(y) * width + x) * 4];
            q[0] = p[2];
            q[1] = p[1];
            q[2] = p[0];
            q[3] = 255;
        }
    return out;
}

XvfbDisplay::~XvfbDisplay() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
    }
}

} // namespace obscura::test
