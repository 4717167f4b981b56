#include "shard.h"

#include <algorithm>
#include <charconv>

#include "util/error.h"

namespace obscura::render_tool {

namespace {

bool parseNumber(const std::string& text, uint32_t& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    return error == std::errc() && ptr == end && !text.empty();
}

} // namespace

Shard parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    Shard shard;
    if (slash == std::string::npos || !parseNumber(text.substr(0, slash), shard.index) ||
        !parseNumber(text.substr(slash + 1), shard.count))
        throw InputError("--shard " + text + ": expected K/N, two whole numbers (e.g. 2/4)");
    if (shard.count == 0 || shard.index == 0 || shard.index > shard.count)
        throw InputError("--shard " + text + ": K must be in 1..N and N at least 1");
    return shard;
}

uint64_t shardHash(const std::string& name) {
    uint64_t hash = 14695981039346656037ull; // FNV-1a 64: offset basis and prime
    for (unsigned char c : name) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    return hash;
}

bool inShard(const std::string& name, const Shard& shard) { return shardHash(name) % shard.count == shard.index - 1; }

std::vector<Job> selectShard(std::vector<Job> jobs, const std::string& spec) {
    if (spec.empty()) return jobs;
    const Shard shard = parseShard(spec);
    jobs.erase(std::remove_if(jobs.begin(), jobs.end(), [&](const Job& job) { return !inShard(job.name, shard); }), jobs.end());
    return jobs;
}

} // namespace obscura::render_tool
