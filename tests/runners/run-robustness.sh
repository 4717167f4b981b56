#!/usr/bin/env bash
# The robustness runs of docs/robustness.md, after tools/run-tests.sh (which
# builds build/ and installs the packages):
#   asan  the loader and robustness tests, the fault tests (tests/faults: failing writes, the
#         shader cache, interrupted batches, device faults), and the obscura-render they run,
#         under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ (any report fails)
#   sync  the tests of build/ that render, again with synchronization validation
#         (VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT; any message fails)
#   fuzz  tests/runners/fuzz.sh for OBSCURA_FUZZ_SECONDS (default 60); fails when clang++ is missing
# usage: bash tests/runners/run-robustness.sh [asan] [sync] [fuzz]     (no argument: all three)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(asan sync fuzz)
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# The loader's tests, the bad-input corpus and the compressed corpus (tests/data/compressed,
# decoded by Draco, meshoptimizer and libwebp).
corpus='^(Loader|BadInputCorpus|Robustness|Confinement|DecodedGeometry|CompressedCorpusCoverage|CompressedCorpusStats)\.|^Corpus/BadInput(AtLoad)?\.|^Compressed/'
# The faults outside the scene; they create devices, so they run without leak detection.
faults='^(IoErrors|ShaderCache|Interrupted|Signals/Interrupted|DeviceFaults)\.'

for stage in "${stages[@]}"; do
  case "$stage" in
  asan)
    # Tests that create a Vulkan device run without leak detection: lavapipe and the Vulkan
    # loader keep allocations until exit that LeakSanitizer would report as leaks.
    asan="$root/build-asan"
    cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOBSCURA_SANITIZE=ON >/dev/null
    cmake --build "$asan" -j"$(nproc)" --target obscura-render loader_tests robustness_tests fault_tests
    gpu='^LoaderRender\.|^Confinement\.AllowOutsideRendersTheScene$|^Corpus/BadInput\..*/box_with_|^Compressed/|^CompressedCorpusStats\.'
    (cd "$asan" &&
      ASAN_OPTIONS="detect_leaks=1" ctest --output-on-failure -j"$(nproc)" --timeout 600 -R "$corpus" -E "$gpu" &&
      ASAN_OPTIONS="detect_leaks=0" ctest --output-on-failure -j"$(nproc)" --timeout 600 -R "$gpu" &&
      ASAN_OPTIONS="detect_leaks=0" ctest --output-on-failure -j"$(nproc)" --timeout 600 -R "$faults")
    ;;
  sync)
    build="${OBSCURA_BUILD_DIR:-$root/build}"
    (cd "$build" && OBSCURA_SYNC_VALIDATION=1 ctest --output-on-failure -j"$(nproc)" --timeout 600 \
      -R "${OBSCURA_SYNC_TESTS:-.}" -E "$corpus|^GltfValidator\.")
    ;;
  fuzz)
    # Not skipped when clang is missing: tools/packages.txt installs it, and a run that asked
    # for fuzzing and did none must not pass.
    if ! command -v clang++ >/dev/null 2>&1; then
      echo "run-robustness: the fuzz stage needs clang++ (tools/install-packages.sh installs clang);" \
           "run 'bash tests/runners/run-robustness.sh asan sync' to leave fuzzing out on purpose" >&2
      exit 1
    fi
    bash "$root/tests/runners/fuzz.sh" "${OBSCURA_FUZZ_SECONDS:-60}"
    ;;
  *) echo "run-robustness: unknown stage '$stage' (asan, sync, fuzz)" >&2; exit 2 ;;
  esac
done
