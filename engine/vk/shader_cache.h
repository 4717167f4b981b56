#pragma once
// The SPIR-V cache folder that ShaderCompiler reads before it runs glslang. An entry is one file
// that carries its whole key (compiler version, the embedded sources' hash, shader, stage and
// defines), a checksum of that key and a checksum of its SPIR-V, so a damaged, truncated or
// foreign file is a miss (compiled again and replaced, with one warning per process), never a
// pipeline built from bad SPIR-V. Entries are written to a temporary file and renamed, so
// processes sharing the folder only ever see whole entries. The folder is kept under a size
// bound: a hit touches the entry's modification time, and after a write the least recently
// used entries are removed until the total is within the bound.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace obscura {

struct ShaderCacheStats {
    uint32_t damaged = 0; // entries found bad and rebuilt
    uint32_t evicted = 0; // entries removed to keep the folder within its bound
};

class ShaderCache {
public:
    // An empty folder turns the cache off. maxBytes bounds the folder's entries.
    ShaderCache(std::filesystem::path folder, uint64_t maxBytes);

    bool enabled() const { return !folder_.empty(); }
    const std::filesystem::path& folder() const { return folder_; }

    // The SPIR-V stored under `key`, or nothing (no entry, or a bad one: then it is removed).
    std::optional<std::vector<uint32_t>> load(const std::string& key);
    // Stores `spirv` under `key`; a folder that cannot be written warns once and is left alone.
    void store(const std::string& key, const std::vector<uint32_t>& spirv);

    const ShaderCacheStats& stats() const { return stats_; }
    // The entry file that holds `key` (for tests that damage it).
    std::filesystem::path entryPath(const std::string& key) const;

    // The bytes of an entry file for `key` (exposed for tests).
    static std::vector<uint8_t> encodeEntry(const std::string& key, const std::vector<uint32_t>& spirv);
    // The SPIR-V of an entry file's bytes when they are whole and hold `key`, else nothing and
    // `why` says what was wrong.
    static std::optional<std::vector<uint32_t>> decodeEntry(const std::vector<uint8_t>& bytes, const std::string& key,
                                                            std::string& why);

private:
    void evictLeastRecentlyUsed(const std::filesystem::path& keep);

    std::filesystem::path folder_;
    uint64_t maxBytes_;
    ShaderCacheStats stats_;
};

// 64-bit FNV-1a: any change of one byte changes it (each step is a bijection of the state).
uint64_t fnv1a64(const void* data, size_t size, uint64_t hash = 1469598103934665603ull);

} // namespace obscura
