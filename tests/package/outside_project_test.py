#!/usr/bin/env python3
"""An outside project's render tests through the installed package, as its user runs them.

usage: outside_project_test.py PREFIX EXAMPLE_DIR WORK_DIR

Copies EXAMPLE_DIR (examples/render-tests: a CMakeLists.txt calling obscura_add_render_tests on
its suite/) into WORK_DIR, configures it against the Obscura installed in PREFIX, and runs its
ctest as a user would:
  - the whole suite with -j2: every scene passes except the one the manifest skips, which ctest
    reports as skipped; each rendered image has the manifest's size (its defaults, a scene's own);
  - -L texgen runs only the scenes labelled texgen; -I 2,2 only the second test of -N's list;
  - with one scene changed to draw another picture, it is a failing ctest test and the others
    still pass.
Exit status: 0 when every step behaves so, 1 otherwise (each difference is printed).
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

from checks import check, finish, paths_and_fresh_work_dir

SUITE = "render-tests-example"  # the manifest's name
PASSING = ["texgen/sphere.gltf", "bump/tiles.gltf"]
SKIPPED = "shading.gltf"
LABELLED_TEXGEN = ["texgen/sphere.gltf"]
SIZES = {"texgen/sphere.gltf": (64, 64), "bump/tiles.gltf": (64, 48)}  # the manifest's defaults, tiles' own height



def run(command, **kwargs):
    print("+ " + " ".join(command), flush=True)
    return subprocess.run(command, capture_output=True, text=True, **kwargs)


def ctest(build, junit, *args):
    """(exit status, {test name: 'passed'|'failed'|'skipped'}) of a ctest run with a JUnit report."""
    result = run(["ctest", "--test-dir", build, "--output-junit", junit, "--output-on-failure", *args])
    print(result.stdout[-4000:] + result.stderr[-2000:])
    outcomes = {}
    for case in ET.parse(junit).getroot().iter("testcase"):
        status = case.get("status")
        outcomes[case.get("name")] = {"run": "failed" if case.find("failure") is not None else "passed",
                                      "fail": "failed", "notrun": "skipped"}.get(status, status)
    return result.returncode, outcomes


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    return struct.unpack(">II", header[16:24]) if header[:8] == b"\x89PNG\r\n\x1a\n" else None


def main():
    prefix, example, work = paths_and_fresh_work_dir(__doc__, 3)
    project = os.path.join(work, "project")
    build = os.path.join(work, "build")
    shutil.copytree(example, project)
    configured = run(["cmake", "-S", project, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}"])
    print(configured.stdout + configured.stderr)
    if configured.returncode != 0:
        print("FAIL the example project does not configure against the installed package")
        return 1

    def name(test):
        return f"{SUITE}/{test}"

    status, outcomes = ctest(build, os.path.join(work, "all.xml"), "-j2")
    check(status == 0, f"ctest -j2 passes (exit {status})")
    expected = {name(t): "passed" for t in PASSING} | {name(SKIPPED): "skipped"}
    check(outcomes == expected, f"every scene passes but {SKIPPED}, skipped: {outcomes}")
    out_dir = os.path.join(build, "obscura-render-tests", SUITE)
    for test in PASSING:
        image = os.path.join(out_dir, os.path.splitext(test)[0] + ".png")
        size = png_size(image) if os.path.exists(image) else None
        check(size == SIZES[test], f"{image} has the manifest's size {SIZES[test]} (it is {size})")

    status, outcomes = ctest(build, os.path.join(work, "label.xml"), "-L", "texgen")
    check(status == 0 and outcomes == {name(t): "passed" for t in LABELLED_TEXGEN},
          f"ctest -L texgen runs only {LABELLED_TEXGEN}: exit {status}, {outcomes}")

    listed = run(["ctest", "--test-dir", build, "-N"]).stdout
    names = re.findall(r"^\s*Test\s+#\d+: (.+?)\s*$", listed, re.MULTILINE)
    status, outcomes = ctest(build, os.path.join(work, "index.xml"), "-I", "2,2")
    check(len(names) == 3 and list(outcomes) == names[1:2],
          f"ctest -I 2,2 runs the second of {names}: {outcomes}")

    # A rendering that changed: the texgen scene now draws the skipped scene's sphere (the same
    # size as its expected image, another picture).
    broken = PASSING[0]
    shutil.copyfile(os.path.join(project, "suite", SKIPPED), os.path.join(project, "suite", broken))
    status, outcomes = ctest(build, os.path.join(work, "changed.xml"), "-j2")
    expected = {name(broken): "failed", name(PASSING[1]): "passed", name(SKIPPED): "skipped"}
    check(status != 0 and outcomes == expected,
          f"a changed image fails its test alone: exit {status}, {outcomes}")

    return finish("outside_project_test")


if __name__ == "__main__":
    sys.exit(main())
