#!/usr/bin/env python3
"""Lists, or runs, the shell commands a Markdown page shows, so a page and its test cannot drift.

    doc_commands.py PAGE.md                    # print each command of the page's ```sh blocks
    doc_commands.py PAGE.md --run --root DIR   # run them in order, print a transcript
    doc_commands.py PAGE.md... --check-links   # every relative [text](link) names a file
    doc_commands.py INDEX.md --check-index     # INDEX links every other .md of its directory

Every line of a ```sh block is one command, run as written by one bash process in block order
(so `export` and `cd` carry over, as in the reader's terminal). A command must exit 0, or the
status its trailing comment names: `rigc compile bad.ma   # exits 1`. Other trailing text after
`#` is a comment, shown to the reader and ignored here.

With --run, the transcript is `$ command` followed by what the command printed (stdout and
stderr interleaved), for FileCheck. A ```text block that directly follows a ```sh block is the
output the page promises: each of its lines, except `...`, must appear in the transcript of that
block, in order (lines may be skipped between them); otherwise the run fails and says which
line is missing. The commands run in --root (default: the current directory).
"""
import argparse
import os
import re
import subprocess
import sys

FENCE = re.compile(r"^```(\S*)\s*$")
EXITS = re.compile(r"#\s*exits\s+(\d+)\s*$")


def blocks(path):
    """[(language, [lines], first line number)] of every fenced block, in order."""
    found, current = [], None
    with open(path, encoding="utf-8") as page:
        for number, line in enumerate(page, 1):
            line = line.rstrip("\n")
            fence = FENCE.match(line)
            if current is None and fence:
                current = (fence.group(1), [], number + 1)
            elif current is not None and line.startswith("```"):
                found.append(current)
                current = None
            elif current is not None:
                current[1].append(line)
    if current is not None:
        sys.exit(f"{path}:{current[2] - 1}: error: unterminated ``` block")
    return found


def split_command(line):
    """(command, expected exit status) of one ```sh line, or None for a blank/comment line."""
    stripped = line.strip()
    if not stripped or stripped.startswith("#"):
        return None
    expected = 0
    exits = EXITS.search(stripped)
    if exits:
        expected = int(exits.group(1))
        stripped = stripped[: exits.start()].rstrip()
    return stripped, expected


def commands(path):
    """[(command, expected status, line number, promised output lines or None)]."""
    result = []
    page_blocks = blocks(path)
    for index, (language, lines, first) in enumerate(page_blocks):
        if language != "sh":
            continue
        promised = None
        if index + 1 < len(page_blocks) and page_blocks[index + 1][0] == "text":
            promised = [l for l in page_blocks[index + 1][1] if l.strip() != "..."]
        block = []
        for offset, line in enumerate(lines):
            parsed = split_command(line)
            if parsed:
                block.append((parsed[0], parsed[1], first + offset))
        if block:
            result.append((block, promised))
    return result


def run(path, root):
    marker = "@@rigc-doc-command-status@@"
    shell = subprocess.Popen(["bash", "--noprofile", "--norc"], cwd=root, stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # One command at a time: write it, read its output up to the status marker.
    for block, promised in commands(path):
        transcript = []
        for command, expected, line in block:
            shell.stdin.write("{\n" + command + "\n} 2>&1 </dev/null\n" + f"echo {marker}$?\n")
            shell.stdin.flush()
            print("$ " + command)
            while True:
                output = shell.stdout.readline()
                if not output:
                    sys.exit(f"{path}:{line}: error: the shell ended during '{command}'")
                if output.startswith(marker):
                    status = int(output[len(marker):])
                    break
                print(output, end="")
                transcript.append(output.rstrip("\n"))
            if status != expected:
                sys.stdout.flush()
                sys.exit(f"{path}:{line}: error: '{command}' exited {status}, expected {expected}")
        if promised:
            position = 0
            for want in promised:
                while position < len(transcript) and transcript[position].rstrip() != want.rstrip():
                    position += 1
                if position == len(transcript):
                    sys.stdout.flush()
                    sys.exit(f"{path}:{block[0][2]}: error: the output the page shows after this "
                             f"block is not what the commands printed; missing line: {want!r}")
                position += 1
    shell.stdin.close()
    shell.wait()


LINK = re.compile(r"\]\(([^)\s]+)\)")


def check_links(pages):
    """Prints each broken relative link as page:line: error; returns how many there were."""
    broken = 0
    for page in pages:
        directory = os.path.dirname(os.path.abspath(page))
        in_code = False
        with open(page, encoding="utf-8") as text:
            for number, line in enumerate(text, 1):
                if line.startswith("```"):
                    in_code = not in_code
                if in_code:
                    continue
                for target in LINK.findall(line):
                    if re.match(r"[a-z]+:", target) or target.startswith("#"):
                        continue  # a URL or an anchor in the same page
                    path = os.path.join(directory, target.split("#")[0])
                    if not os.path.exists(path):
                        print(f"{page}:{number}: error: link to missing file '{target}'")
                        broken += 1
    return broken


def check_index(index):
    """Prints each .md beside `index` that it does not link to; returns how many."""
    directory = os.path.dirname(os.path.abspath(index))
    with open(index, encoding="utf-8") as text:
        linked = {os.path.normpath(t.split("#")[0]) for t in LINK.findall(text.read())}
    missing = [name for name in sorted(os.listdir(directory))
               if name.endswith(".md") and name != os.path.basename(index) and name not in linked]
    for name in missing:
        print(f"{index}: error: does not list {name}")
    return len(missing)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page", nargs="+")
    parser.add_argument("--check-links", action="store_true",
                        help="check that every relative link of the pages names a file")
    parser.add_argument("--check-index", action="store_true",
                        help="check that the page links to every other .md file beside it")
    parser.add_argument("--run", action="store_true", help="run the commands, print a transcript")
    parser.add_argument("--root", default=".", help="directory the commands run in")
    args = parser.parse_args()
    if args.check_index:
        sys.exit(1 if sum(check_index(page) for page in args.page) else 0)
    if args.check_links:
        sys.exit(1 if check_links(args.page) else 0)
    if len(args.page) != 1:
        parser.error("one page at a time, except with --check-links")
    if args.run:
        run(args.page[0], args.root)
    else:
        for block, _ in commands(args.page[0]):
            for command, expected, _ in block:
                print(command + (f"   # exits {expected}" if expected else ""))


if __name__ == "__main__":
    main()
