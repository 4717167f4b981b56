#pragma once
// The tests of a --suite folder: every .gltf / .glb under it, subfolders included (hidden ones
// not), that its manifest (suite_manifest.h) does not exclude. A test's name is the scene's path
// relative to the folder with '/' separators ("sub/box.gltf"), so two scenes of one file name in
// two subfolders are two tests; tests are sorted by name. Each test's expected image is
// NAME.expected.png beside its scene, its output OUT_DIR/SUBFOLDERS/NAME.png, its settings the
// command line's with the manifest's defaults and then its own entry applied.
#include <string>
#include <vector>

#include "jobs.h"
#include "options.h"
#include "suite_manifest.h"

namespace obscura::render_tool {

struct Suite {
    std::string name; // --suite-name, else the manifest's name, else the folder's name
    SuiteManifest manifest;
    std::vector<Job> jobs; // those --only and --shard select
};

// Throws InputError: no such folder, no scene in it, a manifest entry or an --only name that
// names no test, a bad manifest.
Suite collectSuite(const Arguments& args);

// The name reports give the run: the suite's (as above) with --suite, else --suite-name, else
// "obscura-render".
std::string reportSuiteName(const Arguments& args);

} // namespace obscura::render_tool
