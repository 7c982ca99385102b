#!/usr/bin/env python3
"""Runs celldda-gate and checks what it reports, as a user would read it.

    check_gate_run.py OUT_DIR CANDIDATE EXPECTATION... -- GATE [GATE ARGUMENTS...]

The gate runs with `--out OUT_DIR` added; CANDIDATE names the row of gate-summary.json whose
"all" figures the expectations test. An expectation is
  exit=N             the gate's exit status
  FIELD>N, FIELD=N, FIELD<N   a figure of the row (rays, identical, unparsable, unanswered, crashes,
                     hangs, extra, ...); FIELD may be a sum, a+b; N a number or a field
  cases=DIR          DIR holds case files (oracle/cases/ format): each a '#' provenance
                     line, then one line of eight numbers
  output~TEXT        the gate's standard output contains TEXT
  junit=FILE         FILE is JUnit XML (read with xml.etree): per candidate suite the test
                     counts add up, and every failing case carries a ray, the lists and a
                     reproducing command line
"""
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def check_junit(path, errors):
    root = ET.parse(path).getroot()
    if root.tag != "testsuites":
        errors.append(f"{path}: root is {root.tag}")
        return
    tests = failures = 0
    for suite in root.findall("testsuite"):
        cases = suite.findall("testcase")
        failed = [c for c in cases if c.find("failure") is not None]
        if int(suite.get("tests")) != len(cases) or int(suite.get("failures")) != len(failed):
            errors.append(f"suite {suite.get('name')}: counts {suite.get('tests')}/{suite.get('failures')} "
                          f"but {len(cases)} cases, {len(failed)} failing")
        for case in failed:
            text = case.find("failure").text or ""
            for needed in ("ray:", "shrunk:", "reproduce: diff <(echo"):
                if needed not in text:
                    errors.append(f"case {case.get('classname')} {case.get('name')}: no '{needed}' in its failure")
        tests += len(cases)
        failures += len(failed)
    if int(root.get("tests")) != tests or int(root.get("failures")) != failures:
        errors.append(f"testsuites counts {root.get('tests')}/{root.get('failures')}, cases {tests}/{failures}")


def check_cases(directory, errors):
    files = sorted(f for f in os.listdir(directory) if f.endswith(".txt")) if os.path.isdir(directory) else []
    if not files:
        errors.append(f"no case files in {directory}")
    for name in files:
        lines = open(os.path.join(directory, name)).read().splitlines()
        rays = [line for line in lines if line.strip() and not line.startswith("#")]
        if not lines[0].startswith("# celldda-gate: ") or len(rays) != 1 or len(rays[0].split()) != 8:
            errors.append(f"{name}: not a provenance line and one ray")
            continue
        try:
            [float.fromhex(v) for v in rays[0].split()]
        except ValueError:
            errors.append(f"{name}: the ray is not eight hex floats")


def main():
    split = sys.argv.index("--")
    out_dir, candidate, expectations = sys.argv[1], sys.argv[2], sys.argv[3:split]
    command = sys.argv[split + 1:] + ["--out", out_dir]
    run = subprocess.run(command, capture_output=True, text=True)
    rows = {}
    summary = os.path.join(out_dir, "gate-summary.json")
    if os.path.exists(summary):
        for row in json.load(open(summary))["rows"]:
            if row["mode"] == candidate and row["category"] == "all":
                rows = row
    errors = []
    for expectation in expectations:
        if expectation.startswith("output~"):
            if expectation[7:] not in run.stdout:
                errors.append(f"output lacks '{expectation[7:]}'")
            continue
        if expectation.startswith("junit="):
            check_junit(expectation[6:], errors)
            continue
        if expectation.startswith("cases="):
            check_cases(expectation[6:], errors)
            continue
        match = re.fullmatch(r"([a-z_+]+)([=<>])(\w+)", expectation)
        if not match:
            errors.append(f"bad expectation {expectation}")
            continue
        left, op, right = match.groups()
        value = run.returncode if left == "exit" else sum(rows.get(f, 0) for f in left.split("+"))
        wanted = int(right) if right.isdigit() else rows.get(right, -1)
        if not {"=": value == wanted, ">": value > wanted, "<": value < wanted}[op]:
            errors.append(f"{expectation}: {left} is {value}")
    if errors:
        print(run.stdout[-6000:])
        print(run.stderr[-2000:], file=sys.stderr)
        print("FAILED: " + "; ".join(errors))
        return 1
    print(f"ok: {' '.join(expectations)} ({candidate}: {rows})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
