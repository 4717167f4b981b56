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
// rename fails, the temporary is removed and the error propagates (an IoError naming `file`
// and the OS reason where the file system refused: a full disk, a folder that cannot be
// written, `file` being a folder).
void writeFileAtomically(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& write);

// The text (JSON, XML, HTML) as one atomic file.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

// Removes the temporary files being written at this moment. Async-signal-safe (unlink over a
// fixed table): for a signal handler that ends the process before the writes finish.
void removeTemporaryFilesInProgress();

} // namespace obscura
