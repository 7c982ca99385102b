#!/usr/bin/env python3
"""Prints the per-file line and branch figures of a gcovr JSON report (scripts/coverage).

Branches are counted twice: all of them, and without exception edges (those gcov marks
`(throw)`). gcovr 5.2's --exclude-throw-branches drops the marked edges object file by object
file, before merging, and an object file whose copy of an inline function never ran reports the
same edges unmarked: the edges come back. Here they are dropped after merging, where any object
file marked them.

Branches of a line that ran but whose every branch shows no count are dropped too, as
artefacts: gcov (GCC 12) reports no branches for a line that several instantiations share in
one object file, so when the linker keeps such a copy of an inline function, only the discarded
copies elsewhere, which never run, report the line's branches. A line that ran has at least
one branch taken. Every line dropped this way is listed. Also lists every line and branch still
uncovered.
   coverage_summary.py REPORT.json
"""

import json
import sys


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        report = json.load(f)
    rows, missing, artefacts = [], [], []
    totals = [0] * 6
    for entry in sorted(report["files"], key=lambda e: e["file"]):
        figures = [0] * 6  # lines, covered, branches, taken, branches without throw, taken
        for line in entry["lines"]:
            if line.get("gcovr/noncode"):
                continue
            figures[0] += 1
            figures[1] += line["count"] > 0
            if line["count"] == 0:
                missing.append("%s:%d line" % (entry["file"], line["line_number"]))
            branches = line["branches"]
            if line["count"] > 0 and branches and all(b["count"] == 0 for b in branches):
                artefacts.append("%s:%d (%d)" % (entry["file"], line["line_number"], len(branches)))
                branches = []
            for number, branch in enumerate(branches):
                figures[2] += 1
                figures[3] += branch["count"] > 0
                if branch.get("throw"):
                    continue
                figures[4] += 1
                figures[5] += branch["count"] > 0
                if branch["count"] == 0:
                    missing.append("%s:%d branch %d" % (entry["file"], line["line_number"], number))
        totals = [t + f for t, f in zip(totals, figures)]
        rows.append((entry["file"], figures))
    rows.append(("TOTAL", totals))

    def percent(part, whole):
        return "%5.1f%%" % (100.0 * part / whole) if whole else "    --"

    print("%-48s %15s %15s %21s" % ("file", "lines", "branches", "branches (no throw)"))
    for name, f in rows:
        print("%-48s %4d/%4d %s %4d/%4d %s %4d/%4d %s" % (
            name, f[1], f[0], percent(f[1], f[0]), f[3], f[2], percent(f[3], f[2]),
            f[5], f[4], percent(f[5], f[4])))
    print("\nlines that ran with no branch taken, dropped as artefacts (branch count): %s" %
          (", ".join(artefacts) or "none"))
    print("\nnot covered (lines, and branches other than exception edges): %d" % len(missing))
    for item in missing:
        print("  " + item)
    return 0


if __name__ == "__main__":
    sys.exit(main())
