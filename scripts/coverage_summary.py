#!/usr/bin/env python3
"""Prints the per-file line and branch figures of lib/ for a coverage build (scripts/coverage).

Lines come from gcovr's JSON report (REPORT.json), with its exclusions applied. Branches come
from gcov itself, instantiation by instantiation: gcovr 5.2 reads gcov's text output, where a
line that several instantiations of a template share in one object file shows no branches, and
where the branches of a line inlined into several callers are listed copy after copy, which
gcovr then merges across object files by position. Both misreport: the first hides branches,
the second reads a branch that one copy takes and another never does as not covered. Here
`gcov --json-format` gives each function's lines apart (each instantiation of a template is
one function); a function's branch counts are summed over the object files that hold a copy
of it, position by position (the same code), and a line's branches are then those of its
instantiations merged: a branch is taken when any instantiation takes it. Branches are matched
by shape (each one's throw and fallthrough flags, in gcov's order): instantiations whose code
differs on the line (as `if constexpr` or the code of a type parameter makes it) are merged
only with those of the same shape, a list made of copies of the line's shortest shape (what
lambdas of a template leave, one copy per instantiation) is folded onto it, and shapes that
differ only by the two edges of a call (a callee that may throw in one instantiation and
cannot in another) share their other branches. Like gcovr's merge by position, this assumes
that lists of one shape on one line are the same code; it only ever matches lists of one line.
The coverage preset compiles CELLDDA_HOT_INLINE (celldda/exact/ieee.hpp) as plain `inline`,
so that the per-step fast paths are functions of their own too, not copies inside each caller.

The branch figure leaves out exception edges (those gcov marks `throw`, in any instantiation),
as gcovr's --exclude-throw-branches does; they are counted in a column of their own, and all
branches together on a line below the table. Branches of a line that ran but whose every
branch shows no count are dropped, as artefacts, and listed. Exclusions (scripts/coverage-exclusions.txt): a
line that matches a "lines" pattern is left out with its branches, a line that matches a
"branches" pattern keeps its line count but not its branches. Also lists every line and branch
still uncovered.
   coverage_summary.py REPORT.json BUILD_DIR EXCLUSIONS
"""

import collections
import concurrent.futures
import glob
import json
import os
import re
import subprocess
import sys


def gcov_documents(gcda):
    """gcov's JSON documents for one .gcda file (one per source of that object file)."""
    run = subprocess.run(
        ["gcov", "--json-format", "--branch-probabilities", "--stdout",
         "--object-directory", os.path.dirname(gcda), gcda],
        capture_output=True, text=True, check=False)
    documents = []
    for text in run.stdout.splitlines():
        if text.strip():
            documents.append(json.loads(text))
    return documents


def branches_by_line(build_dir, root):
    """{(file, line): {function: [counts, throws]}} for files under lib/, summed over objects."""
    per_line = collections.defaultdict(dict)
    gcdas = sorted(glob.glob(os.path.join(build_dir, "**", "*.gcda"), recursive=True))
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for documents in pool.map(gcov_documents, gcdas):
            for document in documents:
                cwd = document.get("current_working_directory", root)
                for source in document["files"]:
                    path = os.path.relpath(os.path.normpath(os.path.join(cwd, source["file"])), root)
                    if not path.startswith("lib/"):
                        continue
                    for line in source["lines"]:
                        if not line["branches"]:
                            continue
                        counts = [b["count"] for b in line["branches"]]
                        shape = tuple((b["throw"], b["fallthrough"]) for b in line["branches"])
                        functions = per_line[(path, line["line_number"])]
                        key = (line.get("function_name"), shape)
                        held = functions.setdefault(key, [0] * len(counts))
                        functions[key] = [a + b for a, b in zip(held, counts)]
    return per_line


def without_call_edges(shape):
    """The positions of a shape that remain when every call that may throw loses its two edges:
    the normal return (fallthrough) just before the exception edge, and the exception edge."""
    kept, i = [], 0
    while i < len(shape):
        if i + 1 < len(shape) and shape[i + 1][0] and not shape[i][0] and shape[i][1]:
            i += 2
            continue
        if shape[i][0]:
            i += 1
            continue
        kept.append(i)
        i += 1
    return kept


def merged_branches(functions):
    """A line's branches, (taken, throw) each, from {(function, shape): counts}.

    The shape of a branch list is each branch's (throw, fallthrough) flags. A list whose shape
    is the line's shortest one, p, repeated k times is k copies of the line (gcov lists the
    copies of a line that lambdas and inlined functions leave in one function one after the
    other): it is folded onto p, position by position. Lists of other shapes stay apart, one
    group per shape. Within a group a branch is taken when any list takes it. Then a group
    whose shape is another's less the two edges of each call that may throw (the same line
    where the callee cannot throw: a sink that is a lambda without a throw, say) shares its
    other branches with that one, position by position."""
    if not functions:
        return []
    base = min((shape for _, shape in functions), key=len)
    groups = collections.OrderedDict()
    for (_, shape), counts in sorted(functions.items(), key=lambda item: (len(item[0][1]), str(item[0]))):
        size = len(base)
        folds = len(shape) % size == 0 and shape == base * (len(shape) // size)
        group = base if folds else shape
        taken = groups.setdefault(group, [False] * len(group))
        for i, count in enumerate(counts):
            taken[i % len(group)] = taken[i % len(group)] or count > 0
    for shape, taken in groups.items():
        kept = without_call_edges(shape)
        reduced = tuple(shape[i] for i in kept)
        if reduced != shape and reduced in groups:
            other = groups[reduced]
            for j, i in enumerate(kept):
                other[j] = taken[i] = other[j] or taken[i]
    return [(t, flags[0]) for group, taken in groups.items() for t, flags in zip(taken, group)]


def read_exclusions(path):
    patterns = {"lines": [], "branches": []}
    with open(path, encoding="utf-8") as f:
        for text in f:
            fields = text.rstrip("\n").split("\t")
            if len(fields) == 3 and fields[0] in patterns:
                patterns[fields[0]].append(re.compile(fields[1]))
    return patterns


def main():
    if len(sys.argv) != 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    report_path, build_dir, exclusions_path = sys.argv[1:]
    root = os.getcwd()
    with open(report_path, encoding="utf-8") as f:
        report = json.load(f)
    exclusions = read_exclusions(exclusions_path)
    per_line = branches_by_line(build_dir, root)
    rows, missing, artefacts = [], [], []
    totals = [0] * 6
    for entry in sorted(report["files"], key=lambda e: e["file"]):
        with open(entry["file"], encoding="utf-8") as f:
            source = f.read().split("\n")
        figures = [0] * 6  # lines, covered, branches, taken, branches without throw, taken
        for line in entry["lines"]:
            number = line["line_number"]
            text = source[number - 1] if number <= len(source) else ""
            if line.get("gcovr/noncode") or line.get("gcovr/excluded") or \
                    any(p.match(text) for p in exclusions["lines"]):
                continue
            figures[0] += 1
            figures[1] += line["count"] > 0
            if line["count"] == 0:
                missing.append("%s:%d line" % (entry["file"], number))
            if any(p.match(text) for p in exclusions["branches"]):
                continue
            branches = merged_branches(per_line.get((entry["file"], number), {}))
            if line["count"] > 0 and branches and not any(taken for taken, _ in branches):
                artefacts.append("%s:%d (%d)" % (entry["file"], number, len(branches)))
                branches = []
            for index, (taken, thrown) in enumerate(branches):
                figures[2] += 1
                figures[3] += taken
                if thrown:
                    continue
                figures[4] += 1
                figures[5] += taken
                if not taken:
                    missing.append("%s:%d branch %d" % (entry["file"], number, index))
        totals = [t + f for t, f in zip(totals, figures)]
        rows.append((entry["file"], figures))
    rows.append(("TOTAL", totals))

    def percent(part, whole):
        return "%5.1f%%" % (100.0 * part / whole) if whole else "    --"

    # The branch figure is the one without exception edges, as gcovr's --exclude-throw-branches
    # reads them: an exception edge is the unwinding path of a call into a function that is not
    # noexcept, not a branch of the source; lib/ throws nothing of its own (only an allocation
    # can fail). They are counted apart.
    print("%-48s %15s %15s %21s" % ("file", "lines", "branches", "exception edges taken"))
    for name, f in rows:
        print("%-48s %4d/%4d %s %4d/%4d %s %4d/%4d %s" % (
            name, f[1], f[0], percent(f[1], f[0]), f[5], f[4], percent(f[5], f[4]),
            f[3] - f[5], f[2] - f[4], percent(f[3] - f[5], f[2] - f[4])))
    lines_met = totals[1] == totals[0]
    branches_met = totals[4] == 0 or totals[5] >= 0.95 * totals[4]
    print("\ntargets: every line of lib/ covered: %s; at least 95%% of its branches "
          "(exception edges left out) taken: %s" % ("met" if lines_met else "MISSED",
                                                    "met" if branches_met else "MISSED"))
    print("all branches with the exception edges: %d of %d (%s)" %
          (totals[3], totals[2], percent(totals[3], totals[2]).strip()))
    print("\nlines that ran with no branch taken, dropped as artefacts (branch count): %s" %
          (", ".join(artefacts) or "none"))
    print("\nnot covered (lines, and branches other than exception edges): %d" % len(missing))
    for item in missing:
        print("  " + item)
    return 0


if __name__ == "__main__":
    sys.exit(main())
