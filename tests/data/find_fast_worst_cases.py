#!/usr/bin/env python3
"""Writes tests/data/fast_worst_cases.txt: rays whose fast-mode crossing times, computed as
fast_dda.hpp computes them, fall outside [t0, t1] before the clamp.

Fast mode's time of a crossing of boundary B on axis a is fl(fl(B - o) * fl(1 / d)), up to
about 1.5 ulps from the exact (B - o) / d. A ray whose t0 is the double just below the exact
crossing time (or t1 just above it) therefore sees that time land below t0 (above t1) unless
it is clamped. The search draws, with a fixed seed, an origin and a direction with random
significands, picks the first boundary crossed, computes the exact time in rationals and keeps
the rays where the unclamped time is outside the range; float rays are kept where the time,
rounded to float, lands exactly on t0 or t1 (float's ulp absorbs the error, so no float ray
needs the clamp). Reproducible: same seed, same file.
    tests/data/find_fast_worst_cases.py > tests/data/fast_worst_cases.txt
"""
import math
import random
import struct
from fractions import Fraction

SEED = 20261215
WANTED = {"double": 24, "float": 8}


def to_float(x):
    """RN to binary32 (Python's struct rounds to nearest even)."""
    return struct.unpack("f", struct.pack("f", x))[0]


def rounded(x, precision):
    return to_float(x) if precision == "float" else x


def next_up(v, precision):
    if precision == "double":
        return math.nextafter(v, math.inf)
    bits = struct.unpack("I", struct.pack("f", v))[0]
    if v == 0:
        bits = 1
    else:
        bits += 1 if v > 0 else -1
    return struct.unpack("f", struct.pack("I", bits))[0]


def next_down(v, precision):
    return -next_up(-v, precision)


def below(x, precision):
    """The largest value of the precision strictly below the exact rational x."""
    v = rounded(float(x), precision)
    while Fraction(v) >= x:
        v = next_down(v, precision)
    while Fraction(next_up(v, precision)) < x:
        v = next_up(v, precision)
    return v


def above(x, precision):
    """The smallest value of the precision at or above the exact rational x."""
    v = rounded(float(x), precision)
    while Fraction(v) < x:
        v = next_up(v, precision)
    while Fraction(next_down(v, precision)) >= x:
        v = next_down(v, precision)
    return v


def value(rng, low, high, precision):
    return rounded(rng.uniform(low, high), precision)


def fast_time(boundary, o, d, precision):
    """fast_dda.hpp's time, before the clamp, in the ray's precision."""
    return rounded((boundary - o) * (1.0 / d), precision)


def first_boundary(o, d, h):
    """The first boundary (k - h) crossed from o in the direction of d."""
    k = math.floor(o + h)
    return (k + 1 - h) if d > 0 else (k - h)


def search(precision, rng):
    found = []
    while len(found) < WANTED[precision]:
        convention = rng.choice(["cell", "node"])
        h = 0.5 if convention == "cell" else 0.0
        o = [value(rng, -20, 20, precision) for _ in range(3)]
        d = [value(rng, -4, 4, precision) for _ in range(3)]
        a = rng.randrange(3)
        boundary = first_boundary(o[a], d[a], h)
        exact = Fraction(boundary) - Fraction(o[a])
        exact /= Fraction(d[a])
        t = fast_time(boundary, o[a], d[a], precision)
        at_start = rng.random() < 0.5
        if at_start:
            # t0 just below the crossing (a - axis may also start exactly on it).
            t0 = below(exact, precision)
            t1 = rounded(t0 + value(rng, 0, 8, precision), precision)
            outside = t < t0 if precision == "double" else t == t0
        else:
            t1 = above(exact, precision)
            t0 = rounded(t1 - value(rng, 0, 8, precision), precision)
            outside = t > t1 if precision == "double" else t == t1
        if not outside or t0 > t1:
            continue
        end = "t0" if at_start else "t1"
        note = (f"{precision} {convention}: axis {a} crosses {boundary} at the exact time "
                f"{float(exact).hex()}; fast's time {t.hex()} is "
                + ("below t0" if precision == "double" and at_start else
                   "above t1" if precision == "double" else f"rounded onto {end}"))
        found.append((note, precision, convention, o + d + [t0, t1]))
    return found


def main():
    rng = random.Random(SEED)
    print("# Fast mode's worst cases: crossings within an ulp or two of t0 or t1, where the time")
    print("# fast mode computes, fl(fl(B - o) * fl(1 / d)), falls outside [t0, t1] before its")
    print("# clamp (double) or rounds onto t0 or t1 (float). Found by")
    print(f"# tests/data/find_fast_worst_cases.py (seed {SEED}): random o and d, the first")
    print("# boundary crossed on one axis, its exact time in rationals, t0 (or t1) the value of")
    print("# the precision just below (at or above) it. Format: precision convention, then")
    print("# ox oy oz dx dy dz t0 t1 in hex floats. Replayed by tests/fast_worst_cases_test.cpp.")
    for precision in ("double", "float"):
        for note, p, convention, values in search(precision, rng):
            print(f"# {note}")
            print(p, convention, " ".join(v.hex() for v in values))


if __name__ == "__main__":
    main()
