#include "support/test_folder.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/image_compare.h"

namespace obscura::test {

namespace fs = std::filesystem;

std::string freshFolder(const std::string& name) {
    const fs::path folder = fs::path(outputDir()) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder.string();
}

std::string readText(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace obscura::test
