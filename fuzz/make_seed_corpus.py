#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/.

The binary targets get the contract's example rays (tests/data/contract/rays.txt) and the
oracle's hard cases (oracle/cases/*.txt) in the layout of ray_decoder.hpp, plus invalid rays
for fuzz_trace_robust; fuzz_trace_text gets text: ray lines in every syntax and garbage.
Run it again after changing the layout; run_campaign.sh --merge adds the fuzzers' findings.
    fuzz/make_seed_corpus.py
"""
import pathlib
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"
MODES = {"exact": 0, "seed": 1, "fast": 2}


def rays_of(path):
    """The ray lines of a trace input file, as lists of eight Python floats."""
    rays = []
    for line in path.read_text().splitlines():
        fields = line.split()
        if len(fields) != 8 or line.lstrip().startswith("#"):
            continue
        rays.append([float.fromhex(f) if "0x" in f.lower() else float(f) for f in fields])
    return rays


def value_bytes(x, precision):
    """One value: a small integer, half-integer or signed zero by its biased tag, else raw."""
    finite = abs(x) != float("inf") and x == x
    if finite and x == 0:
        return bytes([6, 1 if str(x).startswith("-") else 0])
    if finite and x == int(x) and -128 <= x <= 127:
        return bytes([1]) + struct.pack("<b", int(x))
    if finite and x - 0.5 == int(x - 0.5) and -128 <= x - 0.5 <= 127:
        return bytes([2]) + struct.pack("<b", int(x - 0.5))
    if precision == "double":
        return bytes([0]) + struct.pack("<d", x)
    try:
        return bytes([0]) + struct.pack("<f", x)
    except OverflowError:  # beyond float's range: what strtof reads, an infinity
        return bytes([0]) + struct.pack("<f", x * float("inf"))


def case_bytes(ray, convention="cell", precision="double", mode="exact", level=0):
    flags = (convention == "node") | (precision == "float") << 1 | MODES[mode] << 2
    return bytes([flags, level]) + b"".join(value_bytes(x, precision) for x in ray)


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def binary_corpora():
    contract = rays_of(ROOT / "tests" / "data" / "contract" / "rays.txt")
    cases = [ray for path in sorted((ROOT / "oracle" / "cases").glob("*.txt")) for ray in rays_of(path)]
    for n, ray in enumerate(contract):
        write("fuzz_trace_vs_oracle", f"contract-{n:02d}-cell-double", case_bytes(ray))
        write("fuzz_trace_vs_oracle", f"contract-{n:02d}-node-float-L3", case_bytes(ray, "node", "float", level=3))
        mode = list(MODES)[n % 3]
        write("fuzz_trace_robust", f"contract-{n:02d}-{mode}", case_bytes(ray, "cell", "double", mode, level=n % 8))
    # The hard cases, cycling through the conventions, precisions and levels 0, 1, 3, 7, 31.
    for n, ray in enumerate(cases):
        convention, precision, level = ("cell", "node")[n % 2], ("double", "float")[n // 2 % 2], (0, 1, 3, 7, 31)[n % 5]
        write("fuzz_trace_vs_oracle", f"case-{n:02d}-{convention}-{precision}-L{level}",
              case_bytes(ray, convention, precision, level=level))
    inf, nan, p = float("inf"), float("nan"), lambda e: 2.0 ** e
    invalid = {
        "nan-origin": [nan, 0, 0, 1, 0, 0, 0, 1],
        "inf-direction": [0, 0, 0, inf, 0, 0, 0, 1],
        "inf-t1": [0, 0, 0, 1, 0, 0, 0, inf],
        "zero-direction": [0.5, 0.5, 0.5, 0.0, -0.0, 0.0, 0, 1],
        "reversed-range": [0, 0, 0, 1, 1, 1, 1, 0],
        "index-out-of-range": [2147483000.0, 0, 0, 1, 0, 0, 0, 1000],
        # t + 1 == t at t = 2^60: the seed's accumulated time never reaches t1; the cap stops it.
        "seed-never-stops": [-p(60), 0.5, 0.5, 1, 0, 0, p(60), p(60) + p(10)],
        "subnormal-direction-long": [0.5, 0.5, 0.5, p(-1074), p(-1074), 1, 0, p(60)],
    }
    for name, ray in invalid.items():
        for mode in MODES:
            write("fuzz_trace_robust", f"{name}-{mode}", case_bytes(ray, "node", "double", mode))
    write("fuzz_trace_robust", "level-above-31", case_bytes(contract[0], level=0xF0))
    write("fuzz_trace_robust", "float-overflowing-direction", case_bytes([0, 0, 0, 3e38, 3e38, 0, 0, 1], precision="float"))


def text_corpus():
    lines = {
        "contract-rays": (ROOT / "tests" / "data" / "contract" / "rays.txt").read_text(),
        "decimal": "0.5 0.5 0.5 1 -1 0 0 1\n",
        "exponents": "1e-320 -2.5E+3 0 1e0 0 0 -0 1e308\n",
        "hex-float-limits": "0x1p-1074 0x1.fffffffffffffp+1023 0x1p-149 0x1.fffffep+127 -0x1p-126 0x1p0 0 0x1p1\n",
        "nan-inf": "nan -nan inf -inf INF NaN(123) 0 1\n",
        "overflow-underflow": "1e999 -1e999 1e-999 -1e-999 0x1p2000 0x1p-2000 0 1\n",
        "float-rounding": "0.1 16777217 3.4028235e38 3.4028236e38 1e-46 0 0 1\n",
        "tabs-and-spaces": "\t 1\t2  3\t\t4 5 6   7 8 \t\n",
        "comment-and-blank": "# a comment\n\n   \n#\n1 2 3 4 5 6 7 8\n",
        "seven-numbers": "1 2 3 4 5 6 7\n",
        "nine-numbers": "1 2 3 4 5 6 7 8 9\n",
        "trailing-garbage": "1 2 3 4 5 6 7 8x\n1 2 3 4 5 6 7 8 # not a comment\n",
        "glued-numbers": "1-2 3 4 5 6 7 8\n",
        "signs-only": "+ - +. -. . e 0x p\n",
        "hex-without-digits": "0x 0xp1 0x.p1 0x1p 1 2 3 4\n",
        "crlf": "1 2 3 4 5 6 7 8\r\n",
        "leading-plus": "+1 +2 +3 +0x1p-1 +inf +nan +0 +1\n",
        "long-mantissa": "0." + "9" * 400 + " 1 2 3 4 5 6 7\n",
        "empty": "",
        "no-newline": "1 2 3 4 5 6 7 8",
    }
    for name, text in lines.items():
        write("fuzz_trace_text", name, text.encode())
    write("fuzz_trace_text", "control-bytes", b"1 2 3\x00 4 5 6 7 8\n\xff\xfe 1 2\x0b3 4 5 6 7 8\n")


if __name__ == "__main__":
    binary_corpora()
    text_corpus()
