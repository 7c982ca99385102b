#!/usr/bin/env python3
"""Runs celldda-gate's tree stage and checks what it reports, from gate-summary.json.

    check_tree_stage.py OUT_DIR EXPECTATION... -- GATE [GATE ARGUMENTS...]

The gate runs with `--out OUT_DIR` added. An expectation is
  exit=N                 the gate's exit status
  [VALUE:]FIELD>N, FIELD=N, FIELD<N   a sum of FIELD (rays, nonempty, differences, openvdb,
                         nanovdb, not_compared) over the tree stage's rows; with VALUE, over the rows
                         whose grid, query, space, convention or precision is VALUE (e.g.
                         spans:differences>0, world:rays>0, level-set-sphere/surface:rays>0)
  status=TEXT            the stage's status (passed, failed, skipped)
  output~TEXT            the gate's standard output contains TEXT
Exit status 0 when every expectation holds, 1 otherwise (each failed one printed, with the
gate's output).
"""
import json
import os
import re
import subprocess
import sys


def main():
    split = sys.argv.index("--")
    out_dir, expectations = sys.argv[1], sys.argv[2:split]
    command = sys.argv[split + 1:] + ["--out", out_dir]
    run = subprocess.run(command, capture_output=True, text=True)
    stage = {}
    summary = os.path.join(out_dir, "gate-summary.json")
    if os.path.exists(summary):
        stage = json.load(open(summary)).get("tree_stage", {})
    errors = []
    if not stage:
        errors.append(f"{summary}: no tree_stage")
    for expectation in expectations:
        if expectation.startswith("output~"):
            if expectation[7:] not in run.stdout:
                errors.append(f"output lacks '{expectation[7:]}'")
            continue
        if expectation.startswith("status="):
            if stage.get("status") != expectation[7:]:
                errors.append(f"status {stage.get('status')}, expected {expectation[7:]}")
            continue
        if expectation.startswith("exit="):
            if run.returncode != int(expectation[5:]):
                errors.append(f"exit status {run.returncode}, expected {expectation[5:]}")
            continue
        match = re.fullmatch(r"(?:([a-z/_-]+):)?([a-z_]+)([<>=])(\d+)", expectation)
        if not match:
            errors.append(f"cannot read the expectation '{expectation}'")
            continue
        value_of, field, relation, number = match.group(1), match.group(2), match.group(3), int(match.group(4))
        keys = ("grid", "query", "space", "convention", "precision")
        rows = [row for row in stage.get("rows", [])
                if value_of is None or value_of in (row[key] for key in keys)]
        if not rows:
            errors.append(f"{expectation}: no row{' with ' + value_of if value_of else ''}")
            continue
        value = sum(row[field] for row in rows)
        holds = {"<": value < number, ">": value > number, "=": value == number}[relation]
        if not holds:
            errors.append(f"{expectation}: it is {value}")
    if errors:
        print(run.stdout + run.stderr)
        for error in errors:
            print("FAILED:", error)
        return 1
    print(run.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
