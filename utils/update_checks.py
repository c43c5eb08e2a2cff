#!/usr/bin/env python3
"""Regenerate the CHECK lines of a pass test from what `rigc opt` prints.

Like LLVM's update_test_checks.py: for each `FILE.rir` it runs the command of
its first RUN line (up to the `|`), with %rigc and %s substituted, splits the
output into functions and rewrites, above each `expr @name` of the input, the
block of `; CHECK...` lines into

    ; CHECK-LABEL: expr @name(
    ; CHECK-NEXT:    %0 = input 0
    ...
    ; CHECK-NEXT:  }

Other comment lines (the case's description) stay where they are; a function
the output lacks gets a `; CHECK-NOT:` hint and a warning. The result is what
the tool does now, not what it should do: review every changed line by hand.

usage: utils/update_checks.py [--rigc PATH] FILE.rir...
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

CHECK_LINE = re.compile(r"^\s*;\s*CHECK(-[A-Z]+)?:")
FUNC_LINE = re.compile(r'^expr @("(?:[^"\\]|\\.)*"|[A-Za-z0-9_.]+)\(')


def find_rigc(explicit):
    if explicit:
        return explicit
    if os.environ.get("RIGC"):
        return os.environ["RIGC"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for build in sorted(os.listdir(root)):
        candidate = os.path.join(root, build, "tools", "rigc")
        if build.startswith("build") and os.access(candidate, os.X_OK):
            return candidate
    sys.exit("update_checks.py: cannot find rigc; pass --rigc or set RIGC")


def run_line(path):
    with open(path) as f:
        for line in f:
            m = re.match(r"^\s*;\s*RUN:\s*(.*)$", line)
            if m:
                return m.group(1)
    sys.exit(f"{path}: no RUN line")


def functions_of(output):
    """Maps function name -> its printed lines, '}' included."""
    funcs, current, name = {}, None, None
    for line in output.splitlines():
        m = FUNC_LINE.match(line)
        if m:
            name, current = m.group(1), [line]
            continue
        if current is not None:
            current.append(line)
            if line == "}":
                funcs[name] = current
                current = None
    return funcs


def check_block(lines):
    header = lines[0]
    label = header[: header.index("(") + 1]
    block = [f"; CHECK-LABEL: {label}"]
    for line in lines[1:]:
        block.append(f"; CHECK-NEXT:  {line}")
    return block


def update(path, rigc):
    command = run_line(path).split("|")[0]
    command = command.replace("%rigc", shlex.quote(rigc)).replace("%s", shlex.quote(path))
    result = subprocess.run(command, shell=True, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{path}: `{command}` failed:\n{result.stderr}")
    funcs = functions_of(result.stdout)

    with open(path) as f:
        lines = f.read().splitlines()
    out = []
    for line in lines:
        m = FUNC_LINE.match(line)
        if m:
            # Drop the CHECK lines just above this function (they may be
            # interleaved with nothing else but blank-free comments).
            keep = []
            while out and out[-1].startswith(";") and not out[-1].startswith("; RUN:"):
                keep.append(out.pop())
            keep.reverse()
            out.extend(l for l in keep if not CHECK_LINE.match(l))
            name = m.group(1)
            if name in funcs:
                out.extend(check_block(funcs[name]))
            else:
                print(f"{path}: warning: @{name} is not in the output", file=sys.stderr)
                out.append(f"; CHECK-NOT: expr @{name}(")
        out.append(line)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rigc", help="the rigc binary (default: $RIGC or build*/tools/rigc)")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    rigc = find_rigc(args.rigc)
    for path in args.files:
        update(path, rigc)


if __name__ == "__main__":
    main()
