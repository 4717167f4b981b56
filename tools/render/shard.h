#pragma once
// --shard K/N: the tests whose name hashes to shard K of N. The hash is 64-bit FNV-1a of the
// name's UTF-8 bytes, taken modulo N (shard K holds the names whose hash % N == K - 1), so a
// test's shard depends on its name and N alone: adding or removing a test moves no other test,
// and the N shards are a partition of the tests.
#include <cstdint>
#include <string>
#include <vector>

#include "jobs.h"

namespace obscura::render_tool {

struct Shard {
    uint32_t index = 1, count = 1; // K and N, 1 <= K <= N
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N"; throws InputError naming what is wrong.
Shard parseShard(const std::string& text);
uint64_t shardHash(const std::string& name);
bool inShard(const std::string& name, const Shard& shard);
// The jobs of the shard, in their order; an empty spec keeps every job.
std::vector<Job> selectShard(std::vector<Job> jobs, const std::string& spec);

} // namespace obscura::render_tool
