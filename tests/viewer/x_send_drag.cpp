// obscura-x-send-drag: a mouse drag (or wheel steps) sent to the obscura-view window on
// $DISPLAY as X events, so the viewer's GLFW mouse path can be tested without a person.
//   obscura-x-send-drag BUTTON X0 Y0 X1 Y1    BUTTON 1 left, 3 right; 4/5 wheel up/down (X1 Y1 ignored)
// Waits up to 30 s for the window; exit 0 when the events were sent, 1 otherwise.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <X11/Xlib.h>

namespace {

Window findViewer(Display* display, Window root) {
    Window rootReturn, parent, *children = nullptr;
    unsigned int count = 0;
    Window found = 0;
    if (!XQueryTree(display, root, &rootReturn, &parent, &children, &count)) return 0;
    for (unsigned int i = 0; i < count && !found; ++i) {
        char* name = nullptr;
        if (XFetchName(display, children[i], &name) && name) {
            if (std::strncmp(name, "obscura-view", 12) == 0) found = children[i];
            XFree(name);
        }
    }
    if (children) XFree(children);
    return found;
}

void send(Display* display, Window window, XEvent& event, long mask) {
    event.xany.display = display;
    event.xany.window = window;
    XSendEvent(display, window, True, mask, &event);
}

// The pointer's place in a motion or button event: at (x, y) of the window, on root's screen.
template <typename PointerEvent> void placePointer(PointerEvent& e, Window root, int x, int y) {
    e.root = root;
    e.x = x;
    e.y = y;
    e.same_screen = True;
}

void motion(Display* display, Window window, Window root, int x, int y, unsigned int state) {
    XEvent e{};
    e.type = MotionNotify;
    placePointer(e.xmotion, root, x, y);
    e.xmotion.state = state;
    send(display, window, e, PointerMotionMask);
}

void button(Display* display, Window window, Window root, int type, unsigned int which, int x, int y) {
    XEvent e{};
    e.type = type;
    placePointer(e.xbutton, root, x, y);
    e.xbutton.button = which;
    send(display, window, e, type == ButtonPress ? ButtonPressMask : ButtonReleaseMask);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: %s BUTTON X0 Y0 X1 Y1\n", argv[0]);
        return 2;
    }
    const unsigned int which = unsigned(std::atoi(argv[1]));
    const int x0 = std::atoi(argv[2]), y0 = std::atoi(argv[3]), x1 = std::atoi(argv[4]), y1 = std::atoi(argv[5]);
    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "cannot open display %s\n", std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "(unset)");
        return 1;
    }
    const Window root = DefaultRootWindow(display);
    Window window = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!(window = findViewer(display, root)) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!window) {
        std::fprintf(stderr, "no obscura-view window appeared\n");
        XCloseDisplay(display);
        return 1;
    }
    motion(display, window, root, x0, y0, 0);
    button(display, window, root, ButtonPress, which, x0, y0);
    if (which <= 3) {
        const unsigned int held = which == 1 ? Button1Mask : which == 2 ? Button2Mask : Button3Mask;
        for (int step = 1; step <= 10; ++step)
            motion(display, window, root, x0 + (x1 - x0) * step / 10, y0 + (y1 - y0) * step / 10, held);
        button(display, window, root, ButtonRelease, which, x1, y1);
    } else {
        button(display, window, root, ButtonRelease, which, x0, y0);
    }
    XSync(display, False);
    XCloseDisplay(display);
    return 0;
}
