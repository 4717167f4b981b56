#include "x_shm_window.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <poll.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

#include "util/error.h"

namespace obscura::view {
namespace {

constexpr int kServerTimeoutMs = 5000;

// XShmAttach reports failure asynchronously, as an X error; this handler notes it during the
// round trip that follows the request (Xlib's handler is process-wide: it is set only then).
int attachError = 0;
int noteAttachError(Display*, XErrorEvent* e) {
    attachError = e->error_code;
    return 0;
}

std::string hex(unsigned long v) {
    char text[24];
    std::snprintf(text, sizeof(text), "0x%lx", v);
    return text;
}

} // namespace

struct XShmWindow::Connection {
    Display* display = nullptr;
    ::Window window = 0;
    GC gc = nullptr;
    Visual* visual = nullptr;
    int depth = 0;
    int completionType = 0;
    ~Connection() {
        if (gc) XFreeGC(display, gc);
        if (display) XCloseDisplay(display);
    }
};

struct XShmWindow::Segment::State {
    Display* display = nullptr;
    XShmSegmentInfo info{};
    XImage* image = nullptr;
    bool attached = false;
    ~State() {
        if (attached) {
            XShmDetach(display, &info);
            XSync(display, False);
        }
        if (image) {
            image->data = nullptr; // the segment's memory, not Xlib's to free
            XDestroyImage(image);
        }
        if (info.shmaddr && info.shmaddr != reinterpret_cast<char*>(-1)) shmdt(info.shmaddr);
    }
};

XShmWindow::XShmWindow(GLFWwindow* glfwWindow) : x_(std::make_unique<Connection>()) {
    Display* glfwDisplay = glfwGetX11Display();
    if (!glfwDisplay) throw DeviceError("MIT-SHM presenting needs an X11 window, and GLFW has no X display");
    const std::string name = DisplayString(glfwDisplay);
    x_->window = glfwGetX11Window(glfwWindow);
    XFlush(glfwDisplay); // the window exists on the server before the second connection names it
    x_->display = XOpenDisplay(name.c_str());
    if (!x_->display) throw DeviceError("cannot open a second connection to X display " + name);
    if (!XShmQueryExtension(x_->display)) throw DeviceError("the X server of display " + name + " does not offer MIT-SHM");
    XWindowAttributes attributes{};
    if (!XGetWindowAttributes(x_->display, x_->window, &attributes))
        throw DeviceError("XGetWindowAttributes failed for the viewer's window on display " + name);
    const Visual* v = attributes.visual;
    if (v->c_class != TrueColor || attributes.depth != 24 || v->red_mask != 0xff0000 || v->green_mask != 0xff00 ||
        v->blue_mask != 0xff || ImageByteOrder(x_->display) != LSBFirst)
        throw DeviceError("the window's visual is not 24-bit B G R X TrueColor (depth " + std::to_string(attributes.depth) +
                          ", masks " + hex(v->red_mask) + " " + hex(v->green_mask) + " " + hex(v->blue_mask) +
                          "): MIT-SHM presenting copies B8G8R8A8 pixels as they are");
    x_->visual = attributes.visual;
    x_->depth = attributes.depth;
    x_->completionType = XShmGetEventBase(x_->display) + ShmCompletion;
    XGCValues values{};
    values.graphics_exposures = False;
    x_->gc = XCreateGC(x_->display, x_->window, GCGraphicsExposures, &values);
}

XShmWindow::~XShmWindow() = default;

XShmWindow::Segment::Segment(XShmWindow& owner, uint32_t width, uint32_t height)
    : owner_(owner), width_(width), height_(height), state_(std::make_unique<State>()) {
    Display* d = owner.x_->display;
    State& s = *state_;
    s.display = d;
    s.image = XShmCreateImage(d, owner.x_->visual, unsigned(owner.x_->depth), ZPixmap, nullptr, &s.info, width, height);
    if (!s.image) throw DeviceError("XShmCreateImage " + std::to_string(width) + "x" + std::to_string(height) + " failed");
    if (s.image->bits_per_pixel != 32 || s.image->byte_order != LSBFirst)
        throw DeviceError("XShmCreateImage made " + std::to_string(s.image->bits_per_pixel) +
                          "-bit pixels; MIT-SHM presenting needs 32-bit B G R X");
    const size_t bytes = size_t(s.image->bytes_per_line) * height;
    s.info.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
    if (s.info.shmid < 0) throw DeviceError("shmget of " + std::to_string(bytes) + " bytes failed: " + std::strerror(errno));
    s.info.shmaddr = static_cast<char*>(shmat(s.info.shmid, nullptr, 0));
    const int atError = errno;
    if (s.info.shmaddr == reinterpret_cast<char*>(-1)) {
        shmctl(s.info.shmid, IPC_RMID, nullptr);
        throw DeviceError(std::string("shmat failed: ") + std::strerror(atError));
    }
    s.image->data = s.info.shmaddr;
    s.info.readOnly = True; // the server only reads it
    attachError = 0;
    XErrorHandler previous = XSetErrorHandler(noteAttachError);
    const Status sent = XShmAttach(d, &s.info);
    XSync(d, False);
    XSetErrorHandler(previous);
    shmctl(s.info.shmid, IPC_RMID, nullptr); // freed once both processes have detached
    if (!sent || attachError != 0)
        throw DeviceError("the X server could not attach a shared-memory segment (XShmAttach, X error " +
                          std::to_string(attachError) + "): is the display on another machine?");
    s.attached = true;
}

XShmWindow::Segment::~Segment() {
    try {
        owner_.waitUntilRead(*this);  // the server may still be reading it
    } catch (const std::exception&) { // a wedged server: detach anyway
    }
}

uint8_t* XShmWindow::Segment::pixels() const { return reinterpret_cast<uint8_t*>(state_->image->data); }
size_t XShmWindow::Segment::rowBytes() const { return size_t(state_->image->bytes_per_line); }

std::unique_ptr<XShmWindow::Segment> XShmWindow::createSegment(uint32_t width, uint32_t height) {
    return std::unique_ptr<Segment>(new Segment(*this, width, height));
}

void XShmWindow::put(Segment& segment) {
    XShmPutImage(x_->display, x_->window, x_->gc, segment.state_->image, 0, 0, 0, 0, segment.width_, segment.height_, True);
    XFlush(x_->display);
    segment.putSequence_ = ++putsSent_;
}

void XShmWindow::waitUntilRead(const Segment& segment) {
    Display* d = x_->display;
    while (putsCompleted_ < segment.putSequence_) {
        if (XPending(d) == 0) {
            pollfd p{ConnectionNumber(d), POLLIN, 0};
            if (poll(&p, 1, kServerTimeoutMs) == 0)
                throw DeviceError("the X server did not report reading a shared-memory image within " +
                                  std::to_string(kServerTimeoutMs / 1000) + " s");
            continue;
        }
        XEvent event;
        XNextEvent(d, &event);
        if (event.type == x_->completionType) ++putsCompleted_;
    }
}

} // namespace obscura::view
