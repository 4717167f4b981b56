#!/usr/bin/env bash
# The steps of github-actions.yml, so that they run the same on your machine:
#   ci.sh shard K N OUT   renders shard K of N of the suite into OUT/shard-K/ (its results in
#                         OUT/shard-K/results.json); exit 4 when an image differs
#   ci.sh merge OUT       merges OUT/shard-*/results.json into OUT/report/ (junit.xml, index.html)
# e.g. `ci.sh shard 1 2 out && ci.sh shard 2 2 out; ci.sh merge out`. SUITE (default: suite/ beside
# this script) and OBSCURA_RENDER (default: obscura-render on PATH) change what runs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
suite="${SUITE:-$here/suite}"
render="${OBSCURA_RENDER:-obscura-render}"
usage="usage: ci.sh shard K N OUT | ci.sh merge OUT"
case "${1:-}" in
  shard)
    [ $# -eq 4 ] || { echo "$usage" >&2; exit 2; }
    k="$2" n="$3" out="$4/shard-$2"
    mkdir -p "$out"
    exec "$render" --suite "$suite" --shard "$k/$n" --out-dir "$out" --results "$out/results.json"
    ;;
  merge)
    [ $# -eq 2 ] || { echo "$usage" >&2; exit 2; }
    out="$2"
    shopt -s nullglob
    results=("$out"/shard-*/results.json)
    [ ${#results[@]} -gt 0 ] || { echo "ci.sh merge: no $out/shard-*/results.json" >&2; exit 1; }
    mkdir -p "$out/report"
    exec "$render" merge-reports --junit "$out/report/junit.xml" --html "$out/report/index.html" "${results[@]}"
    ;;
  *)
    echo "$usage" >&2
    exit 2
    ;;
esac
