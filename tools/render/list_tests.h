#pragma once
// --suite DIR --list-tests: the suite's tests as one JSON document on stdout, for a CI system or
// the CMake function that registers one ctest test per scene:
//   {"suite": NAME, "tests": [{"name": "sub/box.gltf", "labels": [...], "skip": REASON or null,
//                              "knownFailure": REASON or null}, ...]}
#include <string>

#include <nlohmann/json.hpp>

#include "options.h"
#include "suite.h"

namespace obscura::render_tool {

nlohmann::json testListJson(const Suite& suite);
int printTestList(const Arguments& args);

} // namespace obscura::render_tool
