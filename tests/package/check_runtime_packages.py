#!/usr/bin/env python3
"""Checks a runtime package list (tools/runtime-packages.txt) against what a program loads.

usage: check_runtime_packages.py LIST PROGRAM [ARG...]

Runs PROGRAM ARG... once under the dynamic linker's trace (LD_DEBUG=files), takes every library
the program itself needs and every module loaded at run time with dlopen (the Vulkan loader's
driver and layers), finds the Debian package owning each (dpkg -S) and compares that set with
LIST (one package a line, '#' comments): a package missing from LIST, or one in LIST that owns
nothing loaded, fails. The libraries those libraries need in turn are left to apt, which installs
a package's dependencies with it.
Exit status: 0 the list matches, 1 it does not, 2 the program could not be traced.
"""
import os
import platform
import re
import subprocess
import sys
import tempfile


def read_list(path):
    with open(path, encoding="utf-8") as f:
        return {line.partition("#")[0].strip() for line in f} - {""}


def library_paths():
    """ldconfig's cache: library file name -> its path, as dlopen and the linker find it."""
    out = subprocess.run(["ldconfig", "-p"], capture_output=True, text=True, check=True).stdout
    machine_tag = {"x86_64": "x86-64", "aarch64": "AArch64"}.get(platform.machine())
    paths = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+) \(([^)]*)\) => (\S+)", line)
        # On a machine with libraries of two word sizes, this machine's own are the ones loaded.
        if m and (machine_tag is None or machine_tag in m.group(2)):
            paths.setdefault(m.group(1), m.group(3))
    return paths


def owning_package(path):
    """The package that installed path; Debian 12 merges /lib into /usr/lib, and dpkg knows one of them."""
    candidates = [path, os.path.realpath(path)]
    for p in list(candidates):
        if p.startswith("/usr/"):
            candidates.append(p[len("/usr"):])
        else:
            candidates.append("/usr" + p)
    for p in candidates:
        result = subprocess.run(["dpkg", "-S", p], capture_output=True, text=True)
        if result.returncode == 0:
            return result.stdout.split(":", 1)[0].strip()
    return None


def traced_loads(command):
    """(libraries the program needs, modules loaded with dlopen): (name, loaded by) pairs."""
    program = os.path.realpath(command[0])
    with tempfile.TemporaryDirectory() as trace_dir:
        env = dict(os.environ, LD_DEBUG="files", LD_DEBUG_OUTPUT=os.path.join(trace_dir, "trace"))
        result = subprocess.run(command, env=env, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"check_runtime_packages: {' '.join(command)} exited {result.returncode}:\n"
                     f"{result.stdout}{result.stderr}")
        lines = []
        for name in os.listdir(trace_dir):
            with open(os.path.join(trace_dir, name), encoding="utf-8", errors="replace") as f:
                lines += f.read().splitlines()
    needed, opened = set(), set()
    for line in lines:
        m = re.search(r"file=(\S+) \[\d+\];\s+(needed|dynamically loaded) by (\S+)", line)
        if not m:
            continue
        name, how, by = m.groups()
        if how == "dynamically loaded":
            opened.add((name, by))
        elif os.path.realpath(by) == program:
            needed.add((name, by))
    if not needed:
        sys.exit(f"check_runtime_packages: no library traced for {program} (LD_DEBUG ignored?)")
    return needed, opened


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    listed = read_list(sys.argv[1])
    needed, opened = traced_loads(sys.argv[2:])
    paths = library_paths()
    wanted = {}  # package -> why
    failures = []
    for (name, by), how in [(n, "needed by") for n in sorted(needed)] + [(o, "opened by") for o in sorted(opened)]:
        path = name if name.startswith("/") else paths.get(name)
        package = owning_package(path) if path else None
        if package is None:
            failures.append(f"{name} ({how} {by}): no Debian package owns it ({path or 'not in ldconfig -p'})")
            continue
        wanted.setdefault(package, f"{path}, {how} {os.path.basename(by)}")
    for package in sorted(wanted.keys() - listed):
        failures.append(f"missing from {sys.argv[1]}: {package} (owns {wanted[package]})")
    for package in sorted(listed - wanted.keys()):
        failures.append(f"needless in {sys.argv[1]}: {package} (owns nothing {os.path.basename(sys.argv[2])} loads)")
    for package in sorted(wanted):
        print(f"{package}: {wanted[package]}")
    for failure in failures:
        print(f"FAIL {failure}")
    print(f"check_runtime_packages: {len(listed)} listed, {len(wanted)} loaded, {len(failures)} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
