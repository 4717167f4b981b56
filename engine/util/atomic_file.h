#pragma once
// Files written whole or not at all: the content goes to a temporary file in the target's
// folder (so the rename stays on one file system), which is renamed over the target only
// once it is complete. An interrupted or failed write leaves the old file (or none), never a
// truncated one.
#include <filesystem>
#include <functional>
#include <string>

namespace obscura {

// Calls write(temporary) and renames the temporary onto `file`; if write throws or the
// rename fails, the temporary is removed and the error (std::runtime_error naming `file`)
// propagates.
void writeFileAtomically(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& write);

// The text (JSON, XML, HTML) as one atomic file.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

} // namespace obscura
