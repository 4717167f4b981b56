#pragma once
// Scenes for the contract tests, written as glTF files (so the loader's parsing of the fields
// under test is part of what is tested): tests/data/box.gltf with a camera placed by yaw,
// pitch and roll, the box moved where the test wants it, and extension fields added.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "image/srgb.h"
#include "support/image_compare.h"

namespace obscura::test {

// Camera-to-world rotation: yaw about +Y, then pitch about the camera's +X, then roll about its -Z
// (view direction). Degrees.
inline glm::dmat3 cameraRotation(double yawDeg, double pitchDeg, double rollDeg) {
    auto rot = [](glm::dvec3 axis, double deg) {
        const double a = glm::radians(deg), c = std::cos(a), s = std::sin(a);
        const glm::dvec3 u = glm::normalize(axis);
        glm::dmat3 m;
        for (int i = 0; i < 3; ++i) {
            glm::dvec3 e(0);
            e[i] = 1;
            m[i] = e * c + glm::cross(u, e) * s + u * glm::dot(u, e) * (1 - c);
        }
        return m;
    };
    return rot({0, 1, 0}, yawDeg) * rot({1, 0, 0}, pitchDeg) * rot({0, 0, -1}, rollDeg);
}

inline nlohmann::json matrixJson(const glm::dmat3& r, glm::dvec3 t) {
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) m.push_back(r[c][k]);
        m.push_back(0.0);
    }
    for (int k = 0; k < 3; ++k) m.push_back(t[k]);
    m.push_back(1.0);
    return m;
}

struct ContractScene {
    nlohmann::json doc;
    std::filesystem::path dir;

    // box.gltf; the camera (node 2) at the origin with rotation `camera`, yfov and aspectRatio;
    // the box (node 1's child) at `boxAt`.
    ContractScene(const std::string& name, const glm::dmat3& camera, double yfov, double aspect, glm::dvec3 boxAt) {
        std::ifstream in(sourcePath("tests/data/box.gltf"));
        doc = nlohmann::json::parse(in);
        dir = std::filesystem::path(outputDir()) / ("contract_" + name);
        std::filesystem::create_directories(dir);
        doc["nodes"][2]["matrix"] = matrixJson(camera, {0, 0, 0});
        doc["nodes"][1]["matrix"] = matrixJson(glm::dmat3(1.0), boxAt);
        doc["cameras"][0] = {{"type", "perspective"},
                             {"perspective", {{"yfov", yfov}, {"aspectRatio", aspect}, {"znear", 0.05}}}};
    }

    void environment(const nlohmann::json& env) {
        doc["extensionsUsed"].push_back("OBSCURA_environment");
        doc["extensions"]["OBSCURA_environment"] = env;
    }
    int image(const std::string& file, const Rgba8Image& pixels) {
        writePng(dir / file, pixels);
        doc["images"].push_back({{"uri", file}});
        return int(doc["images"].size() - 1);
    }
    std::string write(const std::string& file = "scene.gltf") const {
        const auto path = dir / file;
        std::ofstream(path) << doc.dump(1);
        return path.string();
    }
};

// A texture of unrelated texel values (a hash), so that a lookup in the wrong place shows.
inline Rgba8Image hashedImage(uint32_t width, uint32_t height, uint32_t seed) {
    Rgba8Image img;
    img.width = width;
    img.height = height;
    img.pixels.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < size_t(width) * height; ++i) {
        uint32_t h = uint32_t(i) * 2654435761u ^ (seed * 40503u + 0x9e3779b9u);
        for (int c = 0; c < 3; ++c) {
            h ^= h >> 13;
            h *= 0x5bd1e995u;
            h ^= h >> 15;
            img.pixels[i * 4 + size_t(c)] = uint8_t(h >> 24);
        }
        img.pixels[i * 4 + 3] = 255;
    }
    return img;
}

// The unit world direction through the centre of pixel (x, y) (row 0 at the top) of a
// perspective camera with rotation `camera` (double precision, from the contract's camera
// conventions: GL eye space, looking down -Z, the aspect ratio of the image).
inline glm::dvec3 pixelDirection(const glm::dmat3& camera, double yfov, uint32_t width, uint32_t height, uint32_t x, uint32_t y) {
    const double t = std::tan(yfov / 2), aspect = double(width) / double(height);
    const glm::dvec3 eye((2.0 * (x + 0.5) / width - 1.0) * t * aspect, (1.0 - 2.0 * (y + 0.5) / height) * t, -1.0);
    return glm::normalize(camera * eye);
}

} // namespace obscura::test
