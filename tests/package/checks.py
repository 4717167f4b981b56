"""What the package tests share: their arguments, and checks that print and count their outcome."""
import os
import shutil
import sys

failures = []


def check(condition, what):
    """Prints 'ok' or 'FAIL' with what was checked; a failure is counted for finish()."""
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def paths_and_fresh_work_dir(doc, count):
    """The script's count path arguments made absolute (the last one a work folder emptied and made),
    or exits 2 with the script's doc."""
    if len(sys.argv) != count + 1:
        print(doc, file=sys.stderr)
        sys.exit(2)
    paths = [os.path.abspath(a) for a in sys.argv[1:]]
    shutil.rmtree(paths[-1], ignore_errors=True)
    os.makedirs(paths[-1])
    return paths


def finish(name):
    """The exit status: 0 when every check held."""
    print(f"{name}: {len(failures)} problems")
    return 1 if failures else 0
