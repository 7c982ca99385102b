#!/usr/bin/env python3
"""A textbook voxel DDA (Amanatides & Woo) as a celldda-gate candidate: the example of
README's "Check your own DDA".

    naive_dda.py --convention cell|node --precision double|float --level L --max-cells N

Reads rays in the trace text format on standard input and prints their lists (docs/contract.md
section 5). It does what most renderers do: cell convention by adding 1/2 to the origin in
floating point, tMax += tDelta accumulated, ties broken by axis order. The gate finds where
that differs from the exact traversal.
"""
import argparse
import math
import struct
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--convention", choices=["cell", "node"], default="cell")
    parser.add_argument("--precision", choices=["double", "float"], default="double")
    parser.add_argument("--level", type=int, default=0)
    parser.add_argument("--max-cells", type=int, default=1000000)
    args = parser.parse_args()
    # Every operation rounded to the ray's precision: Python's floats are doubles.
    if args.precision == "float":
        def r(x):
            try:
                return struct.unpack("f", struct.pack("f", x))[0]
            except OverflowError:
                return math.copysign(math.inf, x)
    else:
        def r(x):
            return x
    edge = 1 << args.level
    n = 0
    for line in sys.stdin:
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            values = [r(float.fromhex(v) if "0x" in v.lower() else float(v)) for v in line.split()]
        except ValueError:
            values = []
        if len(values) != 8:
            print(f"error {n} unreadable line")
        elif not all(math.isfinite(v) for v in values):
            print(f"error {n} non-finite input")
        elif all(d == 0 for d in values[3:6]):
            print(f"error {n} zero direction")
        elif values[6] > values[7]:
            print(f"error {n} t0 greater than t1")
        else:
            entries, truncated = trace(values, 0.5 if args.convention == "cell" else 0.0, edge, r, args.max_cells)
            print(f"ray {n} {len(entries)}" + (" truncated" if truncated else ""))
            for (i, j, k), t_enter, t_exit in entries:
                print(f"{i} {j} {k} {float.hex(t_enter + 0.0)} {float.hex(t_exit + 0.0)}")
        n += 1
    return 0


def trace(values, offset, edge, r, cap):
    origin, direction, t0, t1 = values[0:3], values[3:6], values[6], values[7]
    voxel, step, t_max, t_delta = [], [], [], []
    for a in range(3):
        position = r(r(origin[a] + offset) + r(direction[a] * t0))
        voxel.append(math.floor(position / edge) * edge)
        if direction[a] == 0:
            step.append(0)
            t_max.append(math.inf)
            t_delta.append(math.inf)
        else:
            boundary = voxel[a] + edge if direction[a] > 0 else voxel[a]
            step.append(edge if direction[a] > 0 else -edge)
            t_max.append(r(t0 + r(r(boundary - position) / direction[a])))
            t_delta.append(r(edge / abs(direction[a])))
    entries, enter = [], t0
    while len(entries) < cap:
        axis = min(range(3), key=lambda a: t_max[a])
        if t_max[axis] > t1:
            entries.append((tuple(voxel), enter, t1))
            return entries, False
        entries.append((tuple(voxel), enter, t_max[axis]))
        enter = t_max[axis]
        voxel[axis] += step[axis]
        t_max[axis] = r(t_max[axis] + t_delta[axis])
    return entries, True


if __name__ == "__main__":
    sys.exit(main())
