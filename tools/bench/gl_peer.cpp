// The OpenGL fixed-function peer: the same scene drawn by Mesa's legacy GL through OSMesa
// (llvmpipe) with tools/gl_reference (textures and vertex buffers uploaded once, GL's own
// texgen and lighting). Generated maps are stood in for by textures of the same size: the
// frame cost of sampling does not depend on the texels. Timed: glClear + draws + glFinish,
// no readback.
#include <chrono>
#include <cstdio>
#include <exception>

#include "bench.h"
#include "gl_reference.h"
#include "image/image_io.h"
#include "scene/gltf_loader.h"

namespace obscura::bench {
namespace {

using Clock = std::chrono::steady_clock;

gl_reference::Options peerOptions(const ViewSetup& view, uint32_t w, uint32_t h) {
    gl_reference::Options o;
    o.width = w;
    o.height = h;
    o.view = view;
    o.missingMap = gl_reference::MissingMap::StandIn;
    return o;
}

} // namespace

bool GlPeer::available() { return true; }

Spread GlPeer::frameTimes(const scene::Scene& s, const ViewSetup& view, uint32_t w, uint32_t h, int warmup, int runs,
                          std::string& note) {
    try {
        gl_reference::FixedFunctionGl gl(s, peerOptions(view, w, h));
        for (int i = 0; i < warmup; ++i) gl.draw();
        std::vector<double> times;
        for (int i = 0; i < runs; ++i) {
            const auto t = Clock::now();
            gl.draw();
            times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
        }
        note = "GL " + gl.rendererName();
        return spreadOf(times);
    } catch (const std::exception& e) {
        note = e.what();
        return {};
    }
}

int runGlChild(const std::string& scenePath, uint32_t size, const std::string& outputPng) {
    const auto start = Clock::now();
    try {
        const scene::Scene s = scene::loadScene(scenePath, {});
        gl_reference::FixedFunctionGl gl(s, peerOptions(cameraView(s, -1, 1.0f), size, size));
        gl.draw();
        // As obscura-render ends: the frame read back and written by the same PNG writer.
        if (!outputPng.empty()) writePng(outputPng, gl.read());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "obscura-bench --gl-child: %s\n", e.what());
        return 3;
    }
    std::printf("{\"total_ms\": %.3f}\n", std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    return 0;
}

} // namespace obscura::bench
