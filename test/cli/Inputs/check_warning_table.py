"""Checks that the warnings table of docs/diagnostics.md and `rigc compile --help` list the
rows of support/Warnings.def: the same names, defaults and descriptions, in the same order.

    python3 check_warning_table.py Warnings.def diagnostics.md HELP.txt

Prints one `error:` line per difference and exits 1 if there is any.
"""
import re
import sys

def_rows = []
for line in open(sys.argv[1], encoding="utf-8"):
    m = re.match(r'\s*WARNING\("([^"]+)",\s*(\w+),\s*(true|false),\s*"(.*)"\)\s*$', line)
    if m:
        def_rows.append((m.group(1), "on" if m.group(3) == "true" else "off", m.group(4)))

doc_rows, in_table = [], False
for line in open(sys.argv[2], encoding="utf-8"):
    if line.startswith("## "):
        in_table = line.strip() == "## Warnings"
        continue
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if in_table and line.startswith("|") and len(cells) == 3 and cells[0] not in ("Name", "---"):
        doc_rows.append(tuple(cells))

help_rows = []
for line in open(sys.argv[3], encoding="utf-8"):
    m = re.match(r"  (\S+)\s+(on|off)\s+(.*\S)\s*$", line)
    if m:
        help_rows.append((m.group(1), m.group(2), m.group(3)))

errors = 0
for what, rows in (("docs/diagnostics.md", doc_rows), ("--help", help_rows)):
    if rows != def_rows:
        errors += 1
        print("error: the warnings of %s differ from support/Warnings.def" % what)
        for want, got in zip(def_rows + [None] * len(rows), rows + [None] * len(def_rows)):
            if want != got:
                print("  Warnings.def: %s\n  %s: %s" % (want, what, got))
                break
if not def_rows:
    errors += 1
    print("error: no WARNING rows in %s" % sys.argv[1])
if errors == 0:
    print("ok: %d warnings, the same in Warnings.def, docs/diagnostics.md and --help" % len(def_rows))
sys.exit(1 if errors else 0)
