#pragma once
// A private X server for one test: Xvfb started with -displayfd (it picks a free display
// number itself, so parallel ctest runs do not collide) and stopped by its pid.
#include <string>
#include <vector>

#include <sys/types.h>

#include "image/image_io.h"

namespace obscura::test {

class XvfbDisplay {
public:
    // framebufferDir: also keep the screen as an XWD file there (Xvfb -fbdir), for screen().
    // serverArguments: more Xvfb options (e.g. "-extension", "MIT-SHM" to switch one off).
    explicit XvfbDisplay(const std::string& framebufferDir = "", const std::vector<std::string>& serverArguments = {});
    ~XvfbDisplay();
    XvfbDisplay(const XvfbDisplay&) = delete;
    XvfbDisplay& operator=(const XvfbDisplay&) = delete;

    bool running() const { return !display_.empty(); }
    const std::string& display() const { return display_; } // ":N"
    const std::string& error() const { return error_; }     // why it did not start
    // "DISPLAY=:N " to put in front of a command line.
    std::string environment() const { return "DISPLAY=" + display_ + " "; }
    // What the X server shows now (RGB, alpha 255), read from the -fbdir file; empty on failure.
    Rgba8Image screen() const;

private:
    pid_t pid_ = -1;
    std::string framebufferDir_, display_, error_;
};

} // namespace obscura::test
