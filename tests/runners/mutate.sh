#!/usr/bin/env bash
# Mutation run: do the tests catch the bugs they are named for?
#
#   bash tests/runners/mutate.sh [--list] [--only SUBSTRING] [--verify [BUILD_DIR]]
#
# --verify checks the table against the tree without building or mutating anything: every
# mutant's `from` text occurs exactly once in its file, and (with BUILD_DIR, whose bin/ holds
# the test binaries) every test filter selects at least one test. ctest runs it
# (Mutants.EveryMutantAppliesToTheTree), so a change that moves a mutated line or renames a
# test must update tests/runners/mutants.txt with it.
#
# Each mutant of tests/runners/mutants.txt is a one-line change a user would see as wrong output or a
# crash on bad input. The script never touches the checkout it is run from: it checks out the
# current commit (HEAD: commit what you want mutated) into a scratch worktree
# ($OBSCURA_MUTATE_DIR, default build-mutate/tree, ignored by git), builds there (build/, with
# ccache when installed, kept between runs so rebuilds are incremental; with CCACHE_BASEDIR
# above both trees the first build reuses the checkout's cache entries), runs each mutant's
# tests on the unchanged tree (they must pass), then per mutant: applies the change (an exact
# text that must occur once in the file), rebuilds only the test binaries it names, runs the
# named tests, restores the file. A mutant is killed when a named test fails; survived when all
# pass; "build error" when the change does not compile (a broken mutant, not a kill).
# Prints a Markdown table and writes it to $OBSCURA_MUTATE_DIR/mutation-report.md.
# Not part of CI: a full run takes tens of minutes (docs/testing.md, "Mutation testing").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
scratch="${OBSCURA_MUTATE_DIR:-$root/build-mutate/tree}"
jobs="${OBSCURA_MUTATE_JOBS:-2}"
only="" list=0 verify=0 verify_build=""
while [ $# -gt 0 ]; do
  case "$1" in
  --list) list=1 ;;
  --only) only="$2"; shift ;;
  --verify) verify=1; if [ $# -gt 1 ] && [ "${2#--}" = "$2" ]; then verify_build="$2"; shift; fi ;;
  *) echo "mutate.sh: unknown argument '$1' (--list, --only SUBSTRING, --verify [BUILD_DIR])" >&2; exit 2 ;;
  esac
  shift
done

# The mutant table, parsed once: name, technique, file, from, to, tests (binary:gtest-filter;...).
parse() {
  python3 - "$root/tests/runners/mutants.txt" "$only" <<'EOF'
import sys
path, only = sys.argv[1], sys.argv[2]
blocks, cur = [], {}
for number, line in enumerate(open(path, encoding="utf-8"), 1):
    if line.startswith("#"):
        continue
    if not line.strip():
        if cur: blocks.append(cur); cur = {}
        continue
    key, sep, value = line.rstrip("\n").partition(": ")
    if not sep or key not in ("name", "technique", "file", "from", "to", "tests", "build"):
        sys.exit(f"{path}:{number}: expected 'key: value' with key name/technique/file/from/to/tests/build")
    cur[key] = value
if cur: blocks.append(cur)
for b in blocks:
    missing = [k for k in ("name", "technique", "file", "from", "to", "tests") if k not in b]
    if missing: sys.exit(f"{path}: mutant {b.get('name', '?')} lacks {', '.join(missing)}")
    if only and only not in b["name"] and only not in b["technique"]: continue
    b.setdefault("build", "")
    print("\x1f".join(b[k] for k in ("name", "technique", "file", "from", "to", "tests", "build")))
EOF
}
mapfile -t mutants < <(parse)
[ ${#mutants[@]} -gt 0 ] || { echo "mutate.sh: no mutant selected" >&2; exit 2; }
if [ "$list" -eq 1 ]; then
  for m in "${mutants[@]}"; do IFS=$'\x1f' read -r name tech file from to tests build <<<"$m"; printf '%-14s %-60s %s\n' "$tech" "$name" "$file"; done
  exit 0
fi

if [ "$verify" -eq 1 ]; then
  printf '%s\n' "${mutants[@]}" | python3 -c '
import fnmatch, os, subprocess, sys
root, build = sys.argv[1], sys.argv[2]
listed, problems, count = {}, 0, 0
def tests_of(binary):  # every test name of a gtest binary, listed once
    if binary not in listed:
        out = subprocess.run([binary, "--gtest_list_tests"], capture_output=True, text=True).stdout
        names, suite = [], ""
        for line in out.splitlines():
            if not line.startswith(" "): suite = line.split("#")[0].strip()
            else: names.append(suite + line.split("#")[0].strip())
        listed[binary] = names
    return listed[binary]
def selects(names, spec):  # a gtest filter: positive patterns, then "-" and negative ones, ":" between
    pos, _, neg = spec.partition("-")
    keep = lambda n, pats: any(fnmatch.fnmatchcase(n, p) for p in pats.split(":") if p)
    return [n for n in names if keep(n, pos or "*") and not keep(n, neg)]
for line in sys.stdin.read().splitlines():
    name, tech, file, frm, to, tests, extra = line.split("\x1f")
    count += 1
    path = os.path.join(root, file)
    if not os.path.isfile(path):
        print(f"mutate.sh: mutant \"{name}\": {file} does not exist", file=sys.stderr); problems += 1; continue
    n = open(path, encoding="utf-8").read().count(frm)
    if n != 1:
        print(f"mutate.sh: mutant \"{name}\": its from text occurs {n} times in {file} (must be once): {frm}", file=sys.stderr)
        problems += 1
    if not build: continue
    for part in tests.split(";"):
        binary, _, spec = part.partition(":")
        exe = os.path.join(build, "bin", binary)
        if not os.access(exe, os.X_OK):
            print(f"mutate.sh: mutant \"{name}\": test binary {exe} not built", file=sys.stderr); problems += 1; continue
        if not selects(tests_of(exe), spec):
            print(f"mutate.sh: mutant \"{name}\": {binary} --gtest_filter={spec} selects no test", file=sys.stderr); problems += 1
if problems:
    sys.exit(f"mutate.sh: {problems} problems in tests/runners/mutants.txt")
print(f"mutate.sh: all {count} mutants apply to the tree" + (f" and select tests in {build}" if build else ""))
' "$root" "$verify_build"
  exit $?
fi

# The scratch worktree at the source checkout's HEAD.
sha="$(git -C "$root" rev-parse HEAD)"
if [ "$(cd "$scratch" 2>/dev/null && git rev-parse --show-toplevel 2>/dev/null)" != "$scratch" ]; then
  git -C "$root" worktree add --detach "$scratch" "$sha" >/dev/null
else
  git -C "$scratch" checkout -q --force --detach "$sha"
fi
[ -z "$(git -C "$scratch" status --porcelain --untracked-files=no)" ] || { echo "mutate.sh: $scratch is not clean" >&2; exit 1; }
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$scratch" -B "$scratch/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >/dev/null

# The targets a mutant needs: its test binaries and its "build" extras (e.g. obscura-render).
binaries_of() { { tr ';' '\n' <<<"$1" | cut -d: -f1; tr ' ' '\n' <<<"${2:-}"; } | grep -v '^$' | sort -u; }
# Runs the tests of a spec "bin:filter;bin:filter"; returns non-zero when any fails.
run_tests() {
  local spec="$1" log="$2" status=0 part bin filter
  : >"$log"
  IFS=';' read -ra parts <<<"$spec"
  for part in "${parts[@]}"; do
    bin="${part%%:*}" filter="${part#*:}"
    timeout 900 "$scratch/build/bin/$bin" --gtest_filter="$filter" --gtest_brief=1 >>"$log" 2>&1 || status=1
  done
  return $status
}

start=$(date +%s)
all_bins=$(for m in "${mutants[@]}"; do IFS=$'\x1f' read -r _ _ _ _ _ tests build <<<"$m"; binaries_of "$tests" "$build"; done | sort -u | tr '\n' ' ')
echo "mutate.sh: $sha in $scratch; ${#mutants[@]} mutants; building $all_bins"
# shellcheck disable=SC2086
cmake --build "$scratch/build" -j"$jobs" --target $all_bins >"$scratch/build-baseline.log" 2>&1 ||
  { echo "mutate.sh: the unchanged tree does not build (see $scratch/build-baseline.log)" >&2; exit 1; }

report="$scratch/mutation-report.md"
{
  echo "| # | technique | mutant (one line) | file | tests run | result | s |"
  echo "|---|---|---|---|---|---|---|"
} >"$report"
# Each distinct set of tests runs once on the unchanged tree, before any mutant.
declare -A baseline=()
b=0
for m in "${mutants[@]}"; do
  IFS=$'\x1f' read -r _ _ _ _ _ tests _ <<<"$m"
  [ -z "${baseline[$tests]:-}" ] || continue
  b=$((b + 1))
  if run_tests "$tests" "$scratch/baseline-$b.log"; then baseline[$tests]=pass; else baseline[$tests]="$scratch/baseline-$b.log"; fi
done
killed=0 survived=0 broken=0 unjudged=0 i=0
for m in "${mutants[@]}"; do
  IFS=$'\x1f' read -r name tech file from to tests build <<<"$m"
  i=$((i + 1))
  t0=$(date +%s)
  log="$scratch/mutant-$i.log"
  result=""
  if [ "${baseline[$tests]}" != pass ]; then
    result="not judged: its tests fail on the unchanged tree (${baseline[$tests]})"
    unjudged=$((unjudged + 1))
  elif ! python3 - "$scratch/$file" "$from" "$to" <<'EOF'
import sys
path, old, new = sys.argv[1:4]
text = open(path, encoding="utf-8").read()
n = text.count(old)
if n != 1:
    sys.exit(f"mutate.sh: '{old}' occurs {n} times in {path} (must be once)")
open(path, "w", encoding="utf-8").write(text.replace(old, new))
EOF
  then
    result="not applied (text not found once)"
    broken=$((broken + 1))
  else
    # shellcheck disable=SC2046
    if ! cmake --build "$scratch/build" -j"$jobs" --target $(binaries_of "$tests" "$build") >"$log" 2>&1; then
      result="build error ($log)"
      broken=$((broken + 1))
    elif run_tests "$tests" "$log"; then
      result="**survived**"
      survived=$((survived + 1))
    else
      result="killed"
      killed=$((killed + 1))
    fi
    git -C "$scratch" checkout -q -- "$file"
  fi
  secs=$(( $(date +%s) - t0 ))
  shown_tests=$(sed 's/;/, /g' <<<"$tests")
  echo "| $i | $tech | $name | \`$file\` | $shown_tests | $result | $secs |" >>"$report"
  printf 'mutate.sh: [%2d/%d] %-9s %-60s %s (%ds)\n' "$i" "${#mutants[@]}" "$tech" "$name" "$result" "$secs"
done
# Leave the scratch build as the unchanged tree.
# shellcheck disable=SC2086
cmake --build "$scratch/build" -j"$jobs" --target $all_bins >/dev/null 2>&1 || true
total=$(( $(date +%s) - start ))
{
  echo
  echo "$killed killed, $survived survived, $broken broken, $unjudged not judged, of ${#mutants[@]} mutants;" \
       "$((total / 60)) min $((total % 60)) s on $(nproc) cores (load when done: $(cut -d' ' -f1-3 /proc/loadavg)); commit $sha."
} >>"$report"
echo
cat "$report"
[ "$survived" -eq 0 ] && [ "$broken" -eq 0 ] && [ "$unjudged" -eq 0 ]
