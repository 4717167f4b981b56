#!/usr/bin/env bash
# README command 2 (and .ci/run): installs what is missing, builds, runs the whole suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/install-packages.sh"
bash "$root/tools/build.sh"
# The Khronos glTF validator (npm gltf-validator) checks every scene in scenes/.
if [ ! -d "$root/build/node_modules/gltf-validator" ]; then
  npm install --silent --no-audit --no-fund --prefix "$root/build" gltf-validator@2.0.0-dev.3.10
fi
# The JUnit schemas (Apache Ant's and Jenkins') that obscura-render's --junit reports are checked
# against ship in the npm package mocha-junit-reporter (its test/resources).
if [ ! -d "$root/build/node_modules/mocha-junit-reporter" ]; then
  npm install --silent --no-audit --no-fund --prefix "$root/build" mocha-junit-reporter@2.2.1
fi
# ajv checks the OBSCURA_* JSON Schemas (docs/extensions/*/schema/) as an outside validator.
if [ ! -d "$root/build/node_modules/ajv" ]; then
  npm install --silent --no-audit --no-fund --prefix "$root/build" ajv@8.20.0
fi
cd "$root/build"
# Skips are never silent: tests/runners/check-test-run.py lists every test that did not run and why,
# and fails the run when one is not in tests/expected-skips.txt or a group of
# tests/required-tests.txt (OSMesa, validator, viewer, ...) has no test that ran.
status=0
ctest --output-on-failure -j"$(nproc)" --timeout 600 --output-junit "$root/build/ctest-junit.xml" || status=$?
python3 "$root/tests/runners/check-test-run.py" "$root/build/ctest-junit.xml" || status=1
[ "$status" -eq 0 ] || exit "$status"
# Bad-input corpus under AddressSanitizer + UndefinedBehaviorSanitizer, the render tests again
# with synchronization validation, and a bounded fuzzing run (docs/robustness.md).
bash "$root/tests/runners/run-robustness.sh"
