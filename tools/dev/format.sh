#!/usr/bin/env bash
# Formats the C++ tree with .clang-format (clang-format from Debian 12), or with --check lists
# the files that do not follow it and exits 1. shaders/ is GLSL (shader_interface.h included):
# it is not formatted as C++.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.h' | grep -v '^shaders/')
if [ "${1:-}" = "--check" ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then echo "not formatted: $f"; bad=1; fi
  done
  [ "$bad" -eq 0 ] && echo "format: ${#files[@]} files follow .clang-format"
  exit "$bad"
fi
clang-format -i "${files[@]}"
