#!/usr/bin/env python3
"""Runs the example CI workflow's own commands locally: two shards on two "runners", then the merge.

usage: ci_example_test.py EXAMPLE_DIR BIN_DIR WORK_DIR

Reads EXAMPLE_DIR/github-actions.yml (examples/render-tests), checks that every step either uses an
action or calls the example's ci.sh, and runs the `run:` steps with the installed programs of
BIN_DIR first on PATH, as GitHub would with a matrix of two shards:
  - each render job in a checkout of its own (a copy of EXAMPLE_DIR in which one scene renders
    another picture, so it fails), its out/ "uploaded" to an artifacts folder, then deleted;
  - the report job in a third checkout, the artifacts "downloaded" into its out/, then merged.
Checks: the shard holding the changed scene exits 4 and the other 0; the two shards' results
together name every test of the suite once; the merged JUnit report has the outcomes of an
unsharded run of the same suite; the merged HTML report's images are all inside its folder.
Exit status: 0 when all hold, 1 otherwise (each difference is printed).
"""
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

from checks import check, finish, paths_and_fresh_work_dir

SHARDS = 2
CHANGED, SOURCE = "texgen/sphere.gltf", "shading.gltf"  # CHANGED's scene replaced by SOURCE's: same size, other picture



def expand(command, values):
    """The command with the workflow's ${{ ... }} expressions replaced by this run's values."""
    def value(m):
        if m.group(1) not in values:
            sys.exit(f"ci_example_test: the workflow uses ${{{{ {m.group(1)} }}}}, which this test does not set")
        return str(values[m.group(1)])
    return re.sub(r"\$\{\{\s*([^}]*?)\s*\}\}", value, command)


def run_steps(job, values, cwd, env):
    """Runs the job's run: steps in cwd; the exit status of the first that fails, else 0."""
    for step in job["steps"]:
        if "run" not in step:
            continue
        command = expand(step["run"], values)
        print(f"+ ({os.path.basename(cwd)}) {command}", flush=True)
        result = subprocess.run(["bash", "-e", "-c", command], cwd=cwd, env=env, capture_output=True, text=True)
        print(result.stdout[-3000:] + result.stderr[-3000:])
        if result.returncode != 0:
            return result.returncode
    return 0


def junit_outcomes(path):
    """{test name: passed|failure|error|skipped}; None when the report was not written."""
    if not os.path.exists(path):
        return None
    outcomes = {}
    for case in ET.parse(path).getroot().iter("testcase"):
        outcome = "passed"
        for kind in ("failure", "error", "skipped"):
            if case.find(kind) is not None:
                outcome = kind
        outcomes[case.get("name")] = outcome
    return outcomes


class ImageSources(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.sources = []

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if (tag, key) in (("img", "src"), ("a", "href")) and value and not value.startswith(("data:", "#")):
                self.sources.append(value)


def checkout(example, work, name):
    """A runner's checkout: examples/render-tests copied, with the changed scene."""
    root = os.path.join(work, name)
    suite = os.path.join(root, "examples", "render-tests")
    shutil.copytree(example, suite)
    shutil.copyfile(os.path.join(suite, "suite", SOURCE), os.path.join(suite, "suite", CHANGED))
    return root


def main():
    example, bin_dir, work = paths_and_fresh_work_dir(__doc__, 3)
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    with open(os.path.join(example, "github-actions.yml"), encoding="utf-8") as f:
        workflow = yaml.safe_load(f)
    jobs = workflow["jobs"]
    for job_name, job in jobs.items():
        for step in job["steps"]:
            check("uses" in step or step["run"].startswith("examples/render-tests/ci.sh "),
                  f"job {job_name}: step '{step.get('name', step.get('uses'))}' is an action or a call of ci.sh")

    artifacts = os.path.join(work, "artifacts")
    os.makedirs(artifacts)
    statuses = {}
    for shard in range(1, SHARDS + 1):
        root = checkout(example, work, f"render-{shard}")
        statuses[shard] = run_steps(jobs["render"], {"matrix.shard": shard, "strategy.job-total": SHARDS}, root, env)
        shutil.copytree(os.path.join(root, "out"), artifacts, dirs_exist_ok=True)  # upload-artifact
        shutil.rmtree(root)  # the runner is gone: the merge has only the artifacts
    report_root = checkout(example, work, "report")
    shutil.copytree(artifacts, os.path.join(report_root, "out"))  # download-artifact, merge-multiple
    merge_status = run_steps(jobs["report"], {}, report_root, env)

    suite = os.path.join(report_root, "examples", "render-tests", "suite")
    listing = json.loads(subprocess.run([os.path.join(bin_dir, "obscura-render"), "--suite", suite, "--list-tests"],
                                        capture_output=True, text=True, check=True).stdout)
    every_test = sorted(t["name"] for t in listing["tests"])
    sharded = []
    changed_shard = None
    for shard in range(1, SHARDS + 1):
        with open(os.path.join(artifacts, f"shard-{shard}", "results.json"), encoding="utf-8") as f:
            names = [t["name"] for t in json.load(f)["tests"]]
        sharded += names
        if CHANGED in names:
            changed_shard = shard
    check(sorted(sharded) == every_test, f"the shards' results name every test once: {sorted(sharded)} against {every_test}")
    check(all(statuses[s] == (4 if s == changed_shard else 0) for s in statuses),
          f"the shard with {CHANGED} (shard {changed_shard}) exits 4, the other 0: {statuses}")

    report = os.path.join(report_root, "out", "report")
    unsharded = os.path.join(work, "unsharded")
    subprocess.run([os.path.join(bin_dir, "obscura-render"), "--suite", suite, "--out-dir", unsharded,
                    "--junit", os.path.join(unsharded, "junit.xml")], capture_output=True, text=True, env=env)
    merged, single = junit_outcomes(os.path.join(report, "junit.xml")), junit_outcomes(os.path.join(unsharded, "junit.xml"))
    check(merged is not None and merged == single and merged.get(CHANGED) == "failure",
          f"the merged JUnit report has the unsharded run's outcomes, {CHANGED} failing "
          f"(merge exit {merge_status}): {merged} against {single}")

    parser = ImageSources()
    page = os.path.join(report, "index.html")
    check(os.path.exists(page), f"the merge wrote the HTML report {page}")
    if os.path.exists(page):
        with open(page, encoding="utf-8") as f:
            parser.feed(f.read())
    outside = [s for s in parser.sources
               if not os.path.realpath(os.path.join(report, s)).startswith(os.path.realpath(report) + os.sep)
               or not os.path.exists(os.path.join(report, s))]
    check(parser.sources and not outside,
          f"the merged HTML report's {len(parser.sources)} images and links lie inside its folder: missing or outside {outside}")

    return finish("ci_example_test")


if __name__ == "__main__":
    sys.exit(main())
