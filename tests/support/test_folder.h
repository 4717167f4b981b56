#pragma once
// Files for tests that run the programs: a fresh folder under the test output, a file's text.
#include <string>

namespace obscura::test {

// OUTPUT_DIR/NAME, emptied and created.
std::string freshFolder(const std::string& name);
// The whole file ("" when it cannot be read).
std::string readText(const std::string& file);

} // namespace obscura::test
