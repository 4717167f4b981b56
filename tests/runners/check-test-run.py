#!/usr/bin/env python3
"""Skip accounting of a full test run (tools/run-tests.sh, and so .ci/run).

usage: check-test-run.py JUNIT_XML [--expected-skips FILE] [--required FILE]

Reads ctest's JUnit report (ctest --output-junit) and
  - prints every test that did not run (GTEST_SKIP, disabled, executable missing) with the
    reason its output gives;
  - fails when one of them is not listed in the expected-skips file (default
    tests/expected-skips.txt: one regular expression on the ctest name per line, then
    "# why"; an empty list means every registered test must run);
  - fails when a required test group (default tests/required-tests.txt: a regular
    expression, then "# what it needs") has no test that ran: a group that was not built
    (OSMesa missing), not registered (node missing) or skipped entirely (no X server) fails
    the run instead of vanishing from it.
It does not pin a total: tests are added all the time; it checks skips and groups.
Exit status: 0 all accounted for, 1 an unexpected skip or a missing group, 2 bad usage.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET


def read_patterns(path):
    """(regex, why, line number) for each non-comment line of a pattern file."""
    out = []
    if not os.path.exists(path):
        return out
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            text, _, why = line.partition("#")
            text = text.strip()
            if not text:
                continue
            try:
                out.append((re.compile(text), why.strip(), number))
            except re.error as e:
                sys.exit(f"check-test-run: {path}:{number}: bad regular expression '{text}': {e}")
    return out


def skip_reason(case):
    """The reason a test gives for not running: the line after gtest's 'Skipped', or ctest's."""
    out = case.findtext("system-out") or ""
    lines = out.splitlines()
    for i, line in enumerate(lines):
        if line.rstrip().endswith(": Skipped") and i + 1 < len(lines):
            return lines[i + 1].strip()
    skipped = case.find("skipped")
    if case.get("status") == "disabled":
        return "disabled (DISABLED_ prefix)"
    if skipped is not None and skipped.get("message") not in (None, "SKIP_REGULAR_EXPRESSION_MATCHED"):
        message = skipped.get("message")
        return lines[0] if lines and lines[0].startswith(message) else message + (": " + lines[0] if lines else "")
    return lines[0] if lines else "no reason given"


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("junit")
    p.add_argument("--expected-skips", default=os.path.join(root, "tests", "expected-skips.txt"))
    p.add_argument("--required", default=os.path.join(root, "tests", "required-tests.txt"))
    args = p.parse_args()
    try:
        cases = ET.parse(args.junit).getroot().iter("testcase")
    except (OSError, ET.ParseError) as e:
        print(f"check-test-run: cannot read the ctest report {args.junit}: {e}", file=sys.stderr)
        return 2
    expected = read_patterns(args.expected_skips)
    required = read_patterns(args.required)

    ran, not_run = [], []
    for case in cases:
        name = case.get("name", "")
        if case.get("status") == "run":
            ran.append(name)
        else:
            not_run.append((name, skip_reason(case)))

    problems = []
    print(f"check-test-run: {len(ran)} tests ran, {len(not_run)} did not run")
    for name, why in not_run:
        allowed = next((pat for pat in expected if pat[0].search(name)), None)
        if allowed:
            print(f"  skipped (expected, {os.path.basename(args.expected_skips)}:{allowed[2]}: {allowed[1]}): {name}: {why}")
        else:
            print(f"  SKIPPED, NOT EXPECTED: {name}: {why}")
            problems.append(f"{name} did not run ({why}) and is not listed in {args.expected_skips}")
    for pattern, what, number in required:
        count = sum(1 for n in ran if pattern.search(n))
        status = f"{count} ran" if count else "NONE RAN"
        print(f"  required group {pattern.pattern} ({what}): {status}")
        if not count:
            problems.append(f"required test group {pattern.pattern} ({what}; {os.path.basename(args.required)}:{number}) "
                            "has no test that ran: not built, not registered or all skipped")
    if problems:
        print("check-test-run: FAILED", file=sys.stderr)
        for problem in problems:
            print("  " + problem, file=sys.stderr)
        return 1
    print("check-test-run: every test expected to run ran")
    return 0


if __name__ == "__main__":
    sys.exit(main())
