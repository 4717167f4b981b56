#pragma once
// glTF 2.0 (.gltf with embedded or relative resources, .glb) to a Scene, through tinygltf.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "scene/scene.h"

namespace obscura::scene {

struct LoadOptions {
    // Folders besides the scene's own from which URIs may be read (--allow-outside).
    std::vector<std::filesystem::path> allowedFolders;
    uint32_t maxImageDimension = 16384;
    uint64_t maxImagePixels = uint64_t(64) << 20; // per image, checked before decoding
    // Bytes the decoded scene may take (accessors, vertices, indices, images), charged before
    // each allocation (--memory-budget); a small file cannot ask for gigabytes.
    uint64_t memoryBudget = uint64_t(4) << 30;
};

// Throws InputError naming the file, the JSON path or object index, and what is wrong.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});

// The same from bytes in memory (fuzzing, tests). `name` names the file in messages (and a
// ".glb" ending selects the binary container, as does the magic); relative URIs resolve
// against, and are confined to, `folder`.
Scene loadSceneFromMemory(const std::vector<unsigned char>& bytes, const std::string& name, const std::filesystem::path& folder,
                          const LoadOptions& options = {});

// The extensions this loader understands (anything else in extensionsRequired is refused).
const std::vector<std::string>& supportedExtensions();

} // namespace obscura::scene
