#!/usr/bin/env python3
"""Instructions and branch mispredictions per step, from celldda-bench-instructions run under
callgrind (valgrind --tool=callgrind --branch-sim=yes): one callgrind dump per measurement,
named by its client request, and the program's own line per measurement with the entries and
rays it traversed. Writes instructions.md (a table per precision, convention and ray set, with
the ratios against OpenVDB's math::DDA and NanoVDB's DDA measured in the same run) and
instructions.json.

Callgrind counts instructions exactly (Ir) and simulates a branch predictor (Bcm: mispredicted
conditional branches, Bim: mispredicted indirect ones): the mispredictions are its model's, not
a CPU's.

  bench/instructions_report.py --entries FILE --dumps DIR --out DIR --compiler TEXT --flags TEXT
"""
import argparse
import glob
import json
import os
import re
import sys


def read_dumps(folder):
    """{name: {event: count}} from every callgrind.out.N dump in `folder`."""
    dumps = {}
    for path in glob.glob(os.path.join(folder, "callgrind.out.*")):
        name, events, totals = None, None, None
        with open(path) as f:
            for line in f:
                if line.startswith("desc: Trigger: Client Request: "):
                    name = line.split(": ", 3)[3].strip()
                elif line.startswith("events: "):
                    events = line.split()[1:]
                elif line.startswith("summary: "):
                    totals = [int(x) for x in line.split()[1:]]
        if name and events and totals:
            dumps[name] = dict(zip(events, totals))
    return dumps


def read_entries(path):
    """{name: (entries, rays)} from the program's output."""
    counted = {}
    pattern = re.compile(r"^(\S+) entries (\d+) rays (\d+)$")
    with open(path) as f:
        for line in f:
            m = pattern.match(line.strip())
            if m:
                counted[m.group(1)] = (int(m.group(2)), int(m.group(3)))
    return counted


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--entries", required=True)
    parser.add_argument("--dumps", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--compiler", required=True)
    parser.add_argument("--flags", required=True)
    args = parser.parse_args()
    dumps, counted = read_dumps(args.dumps), read_entries(args.entries)
    missing = sorted(set(counted) - set(dumps))
    if not counted or missing:
        sys.exit("instructions_report.py: no callgrind dump for " + (", ".join(missing) or "any measurement"))

    rows = []
    for name, (entries, rays) in counted.items():
        kind, implementation, convention, precision, ray_set = name.split("/")
        events = dumps[name]
        per = entries if kind == "step" else rays  # per step, or per ray for the set-up
        mispredicted = events.get("Bcm", 0) + events.get("Bim", 0)
        rows.append({"name": name, "kind": kind, "implementation": implementation, "convention": convention,
                     "precision": precision, "ray_set": ray_set, "entries": entries, "rays": rays,
                     "instructions": events["Ir"], "conditional_branches": events.get("Bc", 0),
                     "mispredicted": mispredicted,
                     "instructions_per": events["Ir"] / per if per else None,
                     "mispredicted_per": mispredicted / per if per else None})

    def baseline(row, implementation):
        for other in rows:
            if (other["implementation"] == implementation and other["kind"] == row["kind"] and
                    other["convention"] == row["convention"] and other["precision"] == row["precision"] and
                    other["ray_set"] == row["ray_set"]):
                return other
        return None

    lines = ["# Instructions per step (callgrind)", "",
             f"Compiler {args.compiler}; flags {args.flags}. Each row: one pass over the ray set, counted by "
             "callgrind (instructions exactly; mispredicted branches by its branch-predictor model, "
             "conditional and indirect together). `step` rows are per entry (step), `setup` rows per ray. "
             "Ratios against OpenVDB's math::DDA (openvdb-dda) and NanoVDB's DDA (nanovdb-dda) of the same "
             "convention, precision and ray set, from the same run.", ""]
    order = lambda r: (r["kind"] != "step", r["precision"], r["convention"], r["ray_set"], r["implementation"])
    groups = {}
    for row in sorted(rows, key=order):
        groups.setdefault((row["kind"], row["precision"], row["convention"], row["ray_set"]), []).append(row)
    for (kind, precision, convention, ray_set), members in groups.items():
        unit = "step" if kind == "step" else "ray (set-up)"
        lines += [f"## {kind}, {precision}, {convention}, {ray_set}", "",
                  f"| implementation | instructions per {unit} | mispredicted branches per {unit} | vs openvdb-dda | vs nanovdb-dda |",
                  "| --- | --- | --- | --- | --- |"]
        for row in members:
            ratios = []
            for implementation in ("openvdb-dda", "nanovdb-dda"):
                other = baseline(row, implementation)
                ok = other and other["instructions_per"] and row["instructions_per"] is not None
                ratios.append(f"{row['instructions_per'] / other['instructions_per']:.2f}x" if ok else "-")
                row["vs_" + implementation] = (row["instructions_per"] / other["instructions_per"]) if ok else None
            ip = f"{row['instructions_per']:.1f}" if row["instructions_per"] is not None else "-"
            mp = f"{row['mispredicted_per']:.3f}" if row["mispredicted_per"] is not None else "-"
            lines.append(f"| {row['implementation']} | {ip} | {mp} | {ratios[0]} | {ratios[1]} |")
        lines.append("")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "instructions.md"), "w") as f:
        f.write("\n".join(lines))
    with open(os.path.join(args.out, "instructions.json"), "w") as f:
        json.dump({"compiler": args.compiler, "flags": args.flags, "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
