#pragma once
// Puts images into a GLFW window through X shared memory (the MIT-SHM extension): the X server
// reads the pixels from a segment both processes map, instead of receiving them through the
// socket. It uses a connection of its own to the window's X server, so its completion events
// never meet GLFW's event loop. Pixels are 32-bit B G R X in memory: the TrueColor visual of
// depth 24 an X server gives by default on a little-endian machine (checked; others refused).
#include <cstddef>
#include <cstdint>
#include <memory>

struct GLFWwindow;

namespace obscura::view {

class XShmWindow {
public:
    // Throws DeviceError saying what is missing: not an X11 window, no MIT-SHM on the server, a
    // visual other than B G R X.
    explicit XShmWindow(GLFWwindow* window);
    ~XShmWindow();
    XShmWindow(const XShmWindow&) = delete;
    XShmWindow& operator=(const XShmWindow&) = delete;

    // One shared-memory image of width x height pixels, attached to the server (a throw if the
    // server cannot attach it: a display on another machine, say).
    class Segment {
    public:
        ~Segment();
        Segment(const Segment&) = delete;
        Segment& operator=(const Segment&) = delete;
        uint8_t* pixels() const;
        size_t rowBytes() const;
        uint32_t width() const { return width_; }
        uint32_t height() const { return height_; }

    private:
        friend class XShmWindow;
        struct State;
        Segment(XShmWindow& owner, uint32_t width, uint32_t height);
        XShmWindow& owner_;
        uint32_t width_, height_;
        std::unique_ptr<State> state_;
        uint64_t putSequence_ = 0; // the put whose completion frees it; 0: never put
    };
    std::unique_ptr<Segment> createSegment(uint32_t width, uint32_t height);

    // Asks the server to draw the segment at the window's origin (asynchronous: it returns once
    // the request is sent). The segment must not be written before waitUntilRead(segment).
    void put(Segment& segment);
    // Returns once the server has finished reading the segment's last put (its completion event).
    void waitUntilRead(const Segment& segment);

private:
    struct Connection;
    std::unique_ptr<Connection> x_;
    uint64_t putsSent_ = 0, putsCompleted_ = 0; // the server completes puts in the order they were sent
};

} // namespace obscura::view
