#!/usr/bin/env python3
"""Fails when a C++ function outside tests/ is longer than 80 lines.

A function's length is counted as clang-tidy's readability-function-size counts it: the line
of its body's closing brace minus the line of its opening brace. The tree follows
.clang-format, so the scan needs no compiler: comments, strings and character literals are
blanked, braces are matched, and a brace opens a function body when it is not inside another
function and the text before it (since the last ';', '{' or '}') has a parameter list and is not
a namespace, class, struct, union, enum or initialiser. Lambdas and local classes count as part
of the function that holds them.

Usage: check-function-length.py [--list] [--limit N] ROOT
  --list   print every function over the limit with its length, allowed or not, and exit 0
Folders scanned: engine/, tools/. The allowance file tests/long-functions-allowed.txt names
path prefixes whose long functions are reported but do not fail (code another issue splits).
"""
import argparse
import pathlib
import re
import sys

SCANNED = ("engine", "tools")
SUFFIXES = (".cpp", ".h", ".hpp", ".cc")
NOT_FUNCTION = re.compile(r"^\s*(template\s*<.*>\s*)?(namespace|class|struct|union|enum)\b", re.S)
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try)\b")


def blank_comments_and_strings(text):
    """The text with comments, string and character literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i)
            delim = text[i + 2 : k]
            j = text.find(")" + delim + '"', k)
            j = n if j < 0 else j + len(delim) + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def is_function_header(header):
    header = re.sub(r"^\s*#.*$", "", header, flags=re.M).strip()  # preprocessor lines
    header = re.sub(r"^(public|private|protected)\s*:", "", header).strip()
    if "(" not in header or NOT_FUNCTION.match(header) or CONTROL.match(header):
        return False
    # An initialiser (`T x = {`, `T x{f(y)}`... ) has '=' outside parentheses before its brace.
    depth = 0
    for ch in header:
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == "=" and depth == 0:
            return False
    return header.rstrip().endswith((")", "const", "override", "final", "noexcept")) or re.search(
        r"\)\s*(const|noexcept|override|final|->.*|:.*)?\s*$", header, re.S) is not None


def long_functions(path, limit):
    text = blank_comments_and_strings(path.read_text(encoding="utf-8", errors="replace"))
    stack = []  # (kind, open line, name) per open brace: kind "function" or "other"
    header_start = 0
    line = 1
    found = []
    for i, ch in enumerate(text):
        if ch == "\n":
            line += 1
        elif ch == "{":
            inside_function = any(kind == "function" for kind, _, _ in stack)
            header = text[header_start:i]
            if not inside_function and is_function_header(header):
                name = re.sub(r"\s+", " ", header.split("(")[0]).strip().split(" ")[-1]
                stack.append(("function", line, name))
            else:
                stack.append(("other", line, ""))
            header_start = i + 1
        elif ch == "}":
            if stack:
                kind, opened, name = stack.pop()
                if kind == "function" and line - opened > limit:
                    found.append((line - opened, opened, name))
            header_start = i + 1
        elif ch == ";":
            header_start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("root")
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    allowance = root / "tests" / "long-functions-allowed.txt"
    allowed = [l.strip() for l in allowance.read_text().splitlines() if l.strip() and not l.startswith("#")]
    failures = []
    for folder in SCANNED:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in SUFFIXES or not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            for length, opened, name in long_functions(path, args.limit):
                ok = any(rel.startswith(prefix) for prefix in allowed)
                print(f"{rel}:{opened}: {name} is {length} lines" + (" (allowed for now)" if ok else ""))
                if not ok:
                    failures.append(rel)
    if failures and not args.list:
        print(f"{len(failures)} function(s) over {args.limit} lines outside tests/: split them into named steps", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
