#pragma once
// Scripted input for tests and demos (--script FILE): one command per line, '#' starts a
// comment. Commands (docs/viewer.md):
//   frame [N]          render and present N frames (default 1)
//   orbit YAW PITCH    orbit the camera, degrees
//   pan DX DY          pan, in window pixels (as a mouse drag)
//   zoom FACTOR        multiply the distance to the pivot (< 1: closer)
//   key NAME           press a key: a letter, a digit, F1-F12, ESCAPE; "shift+L" adds shift
//   cursor X Y         move the mouse to window pixel (X, Y) (no button held; the presets pick there)
//   camera N           select the scene's camera N (as key N+1)
//   light DEGREES      turn the first light about the vertical axis
//   resize W H         resize the window (the swapchain and the renderer follow)
//   screenshot FILE    write the next presented frame to FILE (PNG)
//   sleep MS           wait, handling window events, without drawing
#include <filesystem>
#include <string>
#include <vector>

namespace obscura::view {

struct ScriptCommand {
    std::string name;
    std::vector<std::string> args;
    std::vector<double> numbers; // args parsed as numbers where the command takes numbers
    int line = 0;
};

// Throws InputError naming the file, the line and what was expected.
std::vector<ScriptCommand> loadScript(const std::filesystem::path& file);

// "T", "shift+L", "F12", "1", "ESCAPE" -> GLFW key code and modifier bits; throws InputError.
void parseKeyName(const std::string& name, int& key, int& mods);

} // namespace obscura::view
