#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/.

The binary targets get the contract's example rays (tests/data/contract/rays.txt) and the
oracle's hard cases (oracle/cases/*.txt) in the layout of ray_decoder.hpp, plus invalid rays
for fuzz_trace_robust; fuzz_tree_vs_oracle gets small trees and rays in the layout of
tree_decoder.hpp; fuzz_points_vs_bruteforce gets point sets on cell boundaries and rays in the
layout of points_decoder.hpp; fuzz_trace_text gets text: ray lines in every syntax and garbage.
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


def tree_case_bytes(sizes, where, convention, precision, rays, custom_sizes=0):
    """A tree in tree_decoder.hpp's layout: block sizes choice `sizes` (3: from
    `custom_sizes`), anchor and scale byte `where`, two clusters (one at the anchor, one
    (40, -30, 20) scale steps away), six voxels, a tile attempt at every level, and `rays`:
    (kind, origin cluster, origin values, direction cluster, direction values, t0, t1),
    a cluster None for absolute values, t0 None for -inf, t1 None for +inf."""
    flags = (convention == "node") | (precision == "float") << 1 | sizes << 2
    out = bytes([flags, custom_sizes, where, 1, 5, 3, len(rays) - 1])
    out += struct.pack("<9b", 0, 0, 0, 40, -30, 20, 0, 0, 0)  # the third centre is unused
    for cluster, offset in ((0, (0, 0, 0)), (0, (1, 0, 0)), (0, (-1, 2, -3)), (0, (5, 5, 5)),
                            (1, (0, 0, 0)), (1, (-2, 1, 0))):
        out += bytes([cluster]) + struct.pack("<3b", *offset)
    for level, cluster, offset in ((0, 1, (40, 0, 0)), (1, 0, (-20, 0, 0)), (2, 0, (0, -12, 0))):
        out += bytes([level + 3 * cluster]) + struct.pack("<3b", *offset)
    for origin_cluster, origin, direction_cluster, direction, t0, t1 in rays:
        kind = (origin_cluster is not None) | (direction_cluster is not None) << 1 | \
            (t0 is None) << 2 | (t1 is None) << 3
        out += bytes([kind])
        for cluster, values in ((origin_cluster, origin), (direction_cluster, direction)):
            if cluster is not None:
                out += bytes([cluster])
            out += b"".join(value_bytes(x, precision) for x in values)
        out += b"".join(value_bytes(t, precision) for t in (t0, t1) if t is not None)
    return out


def tree_corpus():
    """Every block-size choice at every anchor, both conventions and precisions in turn, with
    an aimed ray between the clusters, an axis-parallel semi-infinite ray, a diagonal through
    lattice corners (ties), a ray that misses; and invalid rays."""
    rays = [
        (0, (0.5, -0.5, 0), 1, (1, 2, 3), 0, 1),
        (0, (-100.5, 0, 2), None, (1, 0, -0.0), None, None),
        (0, (-3, -3, -3), 0, (3, 3, 3), 0, 1),
        (0, (100, 100, 100), None, (1, 1, 1), 0, None),
    ]
    for sizes in range(4):
        for anchor, anchor_name in enumerate(("origin", "negative", "int32-top", "int32-bottom")):
            n = 4 * sizes + anchor
            convention = ("cell", "node")[(anchor + sizes) % 2]
            precision = ("double", "float")[(anchor // 2 + sizes) % 2]
            where = anchor + 4 * (n % 11)  # the clusters' scale: 2^(top + n % 11 - 7)
            write("fuzz_tree_vs_oracle", f"sizes{sizes}-{anchor_name}-{convention}-{precision}",
                  tree_case_bytes(sizes, where, convention, precision, rays, custom_sizes=n * 7))
    nan = float("nan")
    invalid = [
        (None, (nan, 0, 0), None, (1, 0, 0), 0, 1),
        (0, (0.5, 0.5, 0.5), None, (0.0, -0.0, 0.0), 0, 1),
        (0, (0.5, 0.5, 0.5), None, (1, 1, 1), 1, 0),
        (0, (0.5, 0.5, 0.5), None, (1, 1, 1), nan, None),
    ]
    for precision in ("double", "float"):
        write("fuzz_tree_vs_oracle", f"invalid-rays-{precision}",
              tree_case_bytes(1, 0, "cell", precision, invalid))


def points_case_bytes(map_byte, radius_byte, points, rays, radii=None):
    """A point set in points_decoder.hpp's layout: `points` as three (kind, data...) index
    coordinates each, one radius choice for all (or `radii`, one choice each), and `rays` as
    (origin, direction, t0, t1): origin and direction either ("near", point, (q, q, q)) or
    three doubles, t0 None for 0, t1 None for 64."""
    count_byte = (len(points) - 1) | (0x80 if radii is not None else 0)
    out = bytes([map_byte, count_byte, radius_byte])
    for n, point in enumerate(points):
        for coordinate in point:
            out += bytes([coordinate[0]]) + struct.pack("<b", coordinate[1]) + bytes(coordinate[2:])
        if radii is not None:
            out += bytes([radii[n]])
    out += bytes([len(rays) - 1])
    for origin, direction, t0, t1 in rays:
        kind = (origin[0] == "near") | (direction[0] == "near") << 1 | (t0 is None) << 2 | (t1 is None) << 3
        out += bytes([kind])
        for part in (origin, direction):
            if part[0] == "near":
                out += bytes([part[1]]) + struct.pack("<3b", *part[2])
            else:
                out += b"".join(value_bytes(x, "double") for x in part)
        out += b"".join(value_bytes(t, "double") for t in (t0, t1) if t is not None)
    return out


def points_corpus():
    """Points on cell boundaries (odd halves), just beside them, on leaf boundaries (7.5,
    -8.5) and inside cells, for every map; uniform and per-point radii; rays aimed from near
    one point to near another, along an axis, through a boundary plane; and invalid rays."""
    on = lambda m: (0, m)              # u = m / 2
    moved = lambda m, s: (1, m, s)     # (s % 9) - 4 doubles away
    beside = lambda m, s: (2, m, s)    # +- 2^-(20 + s % 30)
    inside = lambda m, f: (3, m, f)    # + f / 256
    points = [
        (on(1), on(0), on(0)),
        (moved(1, 3), on(1), on(-1)),
        (beside(-1, 0x80 | 20), on(2), on(1)),
        (on(15), on(15), on(-17)),
        (inside(4, 128), inside(-3, 200), on(0)),
        (on(3), beside(3, 5), moved(-3, 8)),
        (on(1), on(0), on(0)),  # the same ball as point 0: a tie
        (inside(-8, 1), on(7), on(-9)),
    ]
    rays = [
        (("near", 0, (-80, 3, 0)), ("near", 3, (0, 0, 0)), None, None),
        ((-20.0, 0.0, 0.0), (1.0, 0.0, 0.0), None, None),
        (("near", 1, (0, 0, 0)), (0.0, 0.0, 1.0), -3.0, None),
        (("near", 4, (40, -40, 40)), ("near", 7, (0, 0, 0)), 0.5, 2.0),
    ]
    for map_byte in range(20):
        write("fuzz_points_vs_bruteforce", f"boundaries-map{map_byte}",
              points_case_bytes(map_byte, 3 + map_byte % 5, points, rays))
    write("fuzz_points_vs_bruteforce", "per-point-radii",
          points_case_bytes(2, 0, points, rays, radii=[0, 1, 2, 3, 4, 5, 6, 7]))
    # Grid points (map byte 20 to 39): each point a voxel and a float offset, the centre
    # T + s (v + w) exact, for the maps whose scale or translation makes it need a tail.
    for map_byte in (22, 27, 32, 37, 39):
        write("fuzz_points_vs_bruteforce", f"grid-points-map{map_byte}",
              points_case_bytes(map_byte, 3 + map_byte % 5, points, rays))
    nan = float("nan")
    invalid = [
        ((nan, 0.0, 0.0), (1.0, 0.0, 0.0), None, None),
        ((0.0, 0.0, 0.0), (0.0, -0.0, 0.0), None, None),
        ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), 2.0, 1.0),
        ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), None, float("inf")),
        ((2.0 ** -70, 0.0, 0.0), (1.0, 0.0, 0.0), None, None),
    ]
    write("fuzz_points_vs_bruteforce", "invalid-rays", points_case_bytes(0, 3, points[:3], invalid))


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
    tree_corpus()
    points_corpus()
    text_corpus()
