#include "vk/shader_cache.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>

#include "util/log.h"

namespace obscura {

namespace fs = std::filesystem;

namespace {

// Entry file: magic, key checksum, SPIR-V checksum, key length, SPIR-V word count (a 32-byte
// header), then the key padded to 4 bytes, then the SPIR-V words.
constexpr char kMagic[8] = {'O', 'B', 'S', 'C', 'S', 'P', 'V', '2'};
constexpr size_t kHeaderBytes = 32;
constexpr const char* kEntrySuffix = ".spvc";
constexpr uint32_t kSpirvMagic = 0x07230203u;

size_t padded4(size_t n) { return (n + 3) & ~size_t(3); }

template <typename T> void put(std::vector<uint8_t>& out, size_t offset, T value) {
    std::memcpy(out.data() + offset, &value, sizeof value);
}
template <typename T> T get(const std::vector<uint8_t>& in, size_t offset) {
    T value;
    std::memcpy(&value, in.data() + offset, sizeof value);
    return value;
}

std::optional<std::vector<uint8_t>> readWhole(const fs::path& file) {
    std::unique_ptr<FILE, decltype(&std::fclose)> in(std::fopen(file.c_str(), "rb"), std::fclose);
    if (!in) return std::nullopt;
    std::vector<uint8_t> bytes;
    uint8_t buffer[65536];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) bytes.insert(bytes.end(), buffer, buffer + n);
    if (std::ferror(in.get())) return std::nullopt;
    return bytes;
}

} // namespace

uint64_t fnv1a64(const void* data, size_t size, uint64_t hash) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < size; ++i) {
        hash ^= bytes[i];
        hash *= 1099511628211ull;
    }
    return hash;
}

ShaderCache::ShaderCache(fs::path folder, uint64_t maxBytes) : folder_(std::move(folder)), maxBytes_(maxBytes) {}

fs::path ShaderCache::entryPath(const std::string& key) const {
    char name[40];
    std::snprintf(name, sizeof name, "%016llx%s", (unsigned long long)fnv1a64(key.data(), key.size()), kEntrySuffix);
    return folder_ / name;
}

std::vector<uint8_t> ShaderCache::encodeEntry(const std::string& key, const std::vector<uint32_t>& spirv) {
    std::vector<uint8_t> out(kHeaderBytes + padded4(key.size()) + spirv.size() * 4, 0);
    std::memcpy(out.data(), kMagic, sizeof kMagic);
    put<uint64_t>(out, 8, fnv1a64(key.data(), key.size()));
    put<uint64_t>(out, 16, fnv1a64(spirv.data(), spirv.size() * 4));
    put<uint32_t>(out, 24, uint32_t(key.size()));
    put<uint32_t>(out, 28, uint32_t(spirv.size()));
    std::memcpy(out.data() + kHeaderBytes, key.data(), key.size());
    std::memcpy(out.data() + kHeaderBytes + padded4(key.size()), spirv.data(), spirv.size() * 4);
    return out;
}

std::optional<std::vector<uint32_t>> ShaderCache::decodeEntry(const std::vector<uint8_t>& bytes, const std::string& key,
                                                              std::string& why) {
    if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
        why = "not an entry of this cache format";
        return std::nullopt;
    }
    const uint32_t keyLength = get<uint32_t>(bytes, 24), words = get<uint32_t>(bytes, 28);
    const size_t spirvOffset = kHeaderBytes + padded4(keyLength);
    if (bytes.size() != spirvOffset + size_t(words) * 4) {
        why = "its size does not match its header (cut short?)";
        return std::nullopt;
    }
    for (size_t i = kHeaderBytes + keyLength; i < spirvOffset; ++i)
        if (bytes[i] != 0) {
            why = "the padding after its key is not zero";
            return std::nullopt;
        }
    const char* storedKey = reinterpret_cast<const char*>(bytes.data() + kHeaderBytes);
    if (get<uint64_t>(bytes, 8) != fnv1a64(storedKey, keyLength)) {
        why = "the checksum of its key does not match";
        return std::nullopt;
    }
    if (keyLength != key.size() || std::memcmp(storedKey, key.data(), keyLength) != 0) {
        why = "it holds another shader (another key)";
        return std::nullopt;
    }
    if (get<uint64_t>(bytes, 16) != fnv1a64(bytes.data() + spirvOffset, size_t(words) * 4)) {
        why = "the checksum of its SPIR-V does not match";
        return std::nullopt;
    }
    std::vector<uint32_t> spirv(words);
    std::memcpy(spirv.data(), bytes.data() + spirvOffset, size_t(words) * 4);
    if (spirv.size() < 5 || spirv[0] != kSpirvMagic) {
        why = "its content is not SPIR-V";
        return std::nullopt;
    }
    return spirv;
}

std::optional<std::vector<uint32_t>> ShaderCache::load(const std::string& key) {
    if (!enabled()) return std::nullopt;
    const fs::path file = entryPath(key);
    const auto bytes = readWhole(file);
    if (!bytes) return std::nullopt;
    std::string why;
    auto spirv = decodeEntry(*bytes, key, why);
    std::error_code ec;
    if (!spirv) {
        stats_.damaged++;
        warnOnce("shader-cache-damaged", "shader cache entry " + file.string() + " is damaged (" + why +
                                             "): compiling the shader again and replacing it (other damaged entries "
                                             "of this run are replaced without a warning)");
        fs::remove(file, ec);
        return std::nullopt;
    }
    // The least recently used entries go first when the folder is over its bound.
    fs::last_write_time(file, fs::file_time_type::clock::now(), ec);
    return spirv;
}

void ShaderCache::store(const std::string& key, const std::vector<uint32_t>& spirv) {
    if (!enabled()) return;
    auto cannotWrite = [&](const std::string& reason) {
        warnOnce("shader-cache-write", "cannot write the shader cache in " + folder_.string() + " (" + reason +
                                           "); rendering goes on, compiling shaders each run");
    };
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec) return cannotWrite(ec.message());
    static std::atomic<unsigned> counter{0};
    const fs::path file = entryPath(key);
    const fs::path tmp =
        folder_ / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    const std::vector<uint8_t> bytes = encodeEntry(key, spirv);
    {
        std::unique_ptr<FILE, decltype(&std::fclose)> out(std::fopen(tmp.c_str(), "wb"), std::fclose);
        if (!out) return cannotWrite(std::strerror(errno));
        const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out.get()) == bytes.size() && std::fflush(out.get()) == 0;
        const int reason = errno;
        if (std::fclose(out.release()) != 0 || !written) {
            fs::remove(tmp, ec);
            return cannotWrite(std::strerror(written ? errno : reason));
        }
    }
    fs::rename(tmp, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return cannotWrite(ec.message());
    }
    evictLeastRecentlyUsed(file);
}

void ShaderCache::evictLeastRecentlyUsed(const fs::path& keep) {
    struct Entry {
        fs::path path;
        fs::file_time_type time;
        uint64_t size;
    };
    std::vector<Entry> entries;
    uint64_t total = 0;
    const auto now = fs::file_time_type::clock::now();
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder_, ec)) {
        std::error_code fileError;
        if (!e.is_regular_file(fileError)) continue;
        const std::string name = e.path().filename().string();
        const auto time = e.last_write_time(fileError);
        if (fileError) continue;
        // A temporary left by a process that was killed while writing it.
        if (name.find(".tmp-") != std::string::npos) {
            if (now - time > std::chrono::hours(1)) fs::remove(e.path(), fileError);
            continue;
        }
        // Entries of the format before checksums: SPIR-V alone, never read any more.
        if (e.path().extension() == ".spv" && name.size() == 20 && name.find_first_not_of("0123456789abcdef") == 16) {
            fs::remove(e.path(), fileError);
            continue;
        }
        if (e.path().extension() != kEntrySuffix) continue;
        const uint64_t size = e.file_size(fileError);
        if (fileError) continue;
        entries.push_back({e.path(), time, size});
        total += size;
    }
    if (total <= maxBytes_) return;
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
    for (const auto& e : entries) {
        if (total <= maxBytes_) break;
        if (e.path == keep) continue;
        std::error_code removeError;
        if (fs::remove(e.path, removeError)) {
            total -= e.size;
            stats_.evicted++;
        }
    }
}

} // namespace obscura
