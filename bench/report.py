#!/usr/bin/env python3
"""Writes the benchmark report from celldda-bench's JSON (with repetitions),
celldda-bench-errors' JSON and celldda-bench-tree-errors' JSON: report.md, figures.json (every
raw figure), time-vs-error.png and time-vs-error-trees-first|spans.png (gnuplot).

  report.py --benchmarks B.json [--errors E.json] [--tree-errors T.json] --out DIR
            --compiler "g++ 12.2" [--compare LABEL=OTHER_BENCHMARKS.json]

Times are medians over the repetitions of the per-repetition figure; ratios are against
OpenVDB's math::DDA<double> in node convention on the same ray set, from the same run, and
for the trees against NanoVDB's firstActive (first) and OpenVDB's VolumeRayIntersector (spans)
on the same scene and rays. Either part may be left out (scripts/bench --trees-only).
"""

import argparse
import json
import math
import os
import statistics
import subprocess

IMPLEMENTATIONS = ["celldda-exact", "celldda-fast", "celldda-seed", "openvdb-dda", "nanovdb-dda",
                   "nanovdb-hdda"]
CELLDDA_MODES = ["celldda-exact", "celldda-fast", "celldda-seed"]
CONVENTIONS = ["cell", "node"]
PRECISIONS = ["double", "float"]
RAY_SETS = ["long", "short", "hard"]
BASELINE = ("openvdb-dda", "node", "double")
TREE_QUERIES = ["first", "spans"]
TREE_IMPLEMENTATIONS = {
    "first": ["celldda-tree-nanovdb", "celldda-tree-openvdb", "celldda-flat", "nanovdb-first-active",
              "nanovdb-hdda"],
    "spans": ["celldda-tree-openvdb", "celldda-tree-nanovdb", "celldda-flat", "openvdb-volume-ray-intersector",
              "openvdb-volume-hdda"],
}
TREE_BASELINES = {"first": "nanovdb-first-active", "spans": "openvdb-volume-ray-intersector"}


def quantile(sorted_values, q):
    """Linear interpolation between closest ranks."""
    position = (len(sorted_values) - 1) * q
    low = math.floor(position)
    high = min(low + 1, len(sorted_values) - 1)
    return sorted_values[low] + (sorted_values[high] - sorted_values[low]) * (position - low)


def summary(values):
    ordered = sorted(values)
    return {"repetitions": ordered, "median": statistics.median(ordered), "min": ordered[0],
            "max": ordered[-1], "q1": quantile(ordered, 0.25), "q3": quantile(ordered, 0.75)}


def read_benchmarks(path):
    """{name: {counter: summary}} over the repetitions (aggregate rows are ignored)."""
    with open(path) as f:
        data = json.load(f)
    samples = {}
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = b.get("run_name", b["name"])
        for counter in ("ns_per_step", "ns_per_ray", "entries_per_ray"):
            if counter in b:
                samples.setdefault(name, {}).setdefault(counter, []).append(b[counter])
    figures = {name: {c: summary(v) for c, v in counters.items()} for name, counters in samples.items()}
    return data.get("context", {}), figures


def read_errors(path):
    with open(path) as f:
        data = json.load(f)
    table = {(r["implementation"], r["convention"], r["precision"], r["ray_set"]): r
             for r in data["results"]}
    return data, table


def step_name(implementation, convention, precision, ray_set):
    return f"step/{implementation}/{convention}/{precision}/{ray_set}"


def setup_name(implementation, convention, precision):
    return f"setup/{implementation}/{convention}/{precision}/short"


def percent(count, total):
    return 100.0 * count / total if total else 0.0


def format_percent(count, total):
    if count == 0:
        return "0"
    value = percent(count, total)
    return f"{value:.2g}" if value < 10 else f"{value:.0f}"


def format_ulps(value):
    return str(value) if value < 10**6 else f"{value:.1e}"


def format_ns(value):
    return f"{value:.3g}" if value < 100 else f"{value:.0f}"


class Report:
    def __init__(self, context, times, errors_data, errors, compiler):
        self.context = context
        self.times = times
        self.errors_data = errors_data
        self.errors = errors
        self.compiler = compiler
        self.targets = []

    def step(self, implementation, convention, precision, ray_set, counter="ns_per_step"):
        figures = self.times.get(step_name(implementation, convention, precision, ray_set))
        return figures[counter]["median"] if figures else float("nan")

    def setup(self, implementation, convention, precision):
        figures = self.times.get(setup_name(implementation, convention, precision))
        return figures["ns_per_ray"]["median"] if figures else float("nan")

    def target(self, text, measured, met):
        add_target(self.targets, text, measured, met)

    def evaluate_targets(self):
        """Issue 10's table, in its order, then what must not change."""
        vdb = self.step(*BASELINE, "long")
        nano_float = self.step("nanovdb-dda", "node", "float", "long")
        exact = self.step("celldda-exact", "cell", "double", "long")
        ratio = exact / vdb
        self.target("exact, cell, double, long: <= 0.5x OpenVDB math::DDA<double> per step",
                    f"{ratio:.2f}x ({format_ns(exact)} ns vs {format_ns(vdb)} ns)", ratio <= 0.5)
        ratio = exact / nano_float
        self.target("exact, cell, double, long: <= 1.5x NanoVDB DDA<float> per step (stretch 1.0x)",
                    f"{ratio:.2f}x ({format_ns(exact)} ns vs {format_ns(nano_float)} ns)",
                    ratio <= 1.5)
        fast = self.step("celldda-fast", "cell", "double", "long")
        ratio = fast / nano_float
        self.target("fast mode, cell, double, long: <= 1.0x NanoVDB DDA<float> per step",
                    f"{ratio:.2f}x ({format_ns(fast)} ns vs {format_ns(nano_float)} ns)", ratio <= 1.0)
        exact_setup = self.setup("celldda-exact", "cell", "double")
        vdb_setup = self.setup(*BASELINE)
        ratio = exact_setup / vdb_setup
        self.target("exact set-up per short ray (cell, double) <= 3x OpenVDB's math::Ray + "
                    "DDA::init (node, double)",
                    f"{ratio:.2f}x ({format_ns(exact_setup)} ns vs {format_ns(vdb_setup)} ns a ray)",
                    ratio <= 3.0)
        exact_short = self.step("celldda-exact", "cell", "double", "short")
        vdb_short = self.step(*BASELINE, "short")
        ratio = exact_short / vdb_short
        self.target("exact per step on short rays (cell, double, set-up included) <= 1.0x OpenVDB "
                    "math::DDA<double>",
                    f"{ratio:.2f}x ({format_ns(exact_short)} ns vs {format_ns(vdb_short)} ns)", ratio <= 1.0)
        missing = {}
        for precision in PRECISIONS:
            rows = [self.errors.get(("celldda-fast", c, precision, "long")) for c in CONVENTIONS]
            rows = [r for r in rows if r]
            missing[precision] = (sum(r["missing"] for r in rows), sum(r["rays"] for r in rows))
        (float_missing, float_rays), (double_missing, double_rays) = missing["float"], missing["double"]
        self.target("fast mode, float, long rays (both conventions): rays with a missing cell no "
                    "more than fast mode in double",
                    f"float {format_percent(float_missing, float_rays)}% ({float_missing} of {float_rays}), "
                    f"double {format_percent(double_missing, double_rays)}% ({double_missing} of {double_rays})",
                    float_rays > 0 and percent(float_missing, float_rays) <= percent(double_missing, double_rays))
        differing = [(k, r["differs"]) for k, r in self.errors.items()
                     if k[0] == "celldda-exact" and r["differs"] > 0]
        total = sum(r["rays"] for k, r in self.errors.items() if k[0] == "celldda-exact")
        self.target("exact: zero differences from the oracle on every ray set "
                    "(both conventions, both precisions, zero-length entries included)",
                    f"{sum(d for _, d in differing)} differing rays of {total}"
                    + ("" if not differing else " in " + ", ".join("/".join(k[1:]) for k, _ in differing)),
                    total > 0 and not differing)
        gaps = []
        for mode in CELLDDA_MODES:
            for precision in PRECISIONS:
                cell = self.step(mode, "cell", precision, "long")
                node = self.step(mode, "node", precision, "long")
                gaps.append((abs(cell / node - 1), mode, precision, cell / node))
        worst = max(gaps)
        self.target("cell vs node in the same celldda mode and precision (long): within 2%",
                    f"worst {worst[1]} {worst[2]}: cell/node = {worst[3]:.3f} ("
                    + ", ".join(f"{m.split('-')[1]} {p} {r:.3f}" for _, m, p, r in sorted(gaps, key=lambda g: (g[1], g[2])))
                    + ")", worst[0] <= 0.02)

    def main_table(self):
        lines = ["| benchmark | ns/step median | spread min–max (IQR) | vs OpenVDB | ns/ray | entries/ray "
                 "| differs % | differs, ignoring 0-length % | missing % | spurious % | cut % "
                 "| median ulps | worst ulps |",
                 "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for ray_set in RAY_SETS:
            baseline = self.step(*BASELINE, ray_set)
            for implementation in IMPLEMENTATIONS:
                for precision in PRECISIONS:
                    for convention in CONVENTIONS:
                        name = step_name(implementation, convention, precision, ray_set)
                        t = self.times.get(name)
                        e = self.errors.get((implementation, convention, precision, ray_set))
                        if t is None or e is None:
                            continue
                        s = t["ns_per_step"]
                        n = e["rays"]
                        lines.append(
                            f"| `{name}` | {format_ns(s['median'])} | {format_ns(s['min'])}–{format_ns(s['max'])} "
                            f"({format_ns(s['q1'])}–{format_ns(s['q3'])}) | {s['median'] / baseline:.2f} "
                            f"| {format_ns(t['ns_per_ray']['median'])} | {t['entries_per_ray']['median']:.1f} "
                            f"| {format_percent(e['differs'], n)} | {format_percent(e['differs_ignoring_zero_length'], n)} "
                            f"| {format_percent(e['missing'], n)} | {format_percent(e['spurious'], n)} "
                            f"| {format_percent(e['truncated'] + e['rejected'], n)} "
                            f"| {format_ulps(e['median_ulps'])} | {format_ulps(e['worst_ulps'])} |")
        return lines

    def setup_table(self):
        baseline = self.setup(*BASELINE)
        lines = ["| benchmark | ns/ray median | spread min–max | vs OpenVDB init |", "| --- | ---: | --- | ---: |"]
        for implementation in IMPLEMENTATIONS:
            for precision in PRECISIONS:
                for convention in CONVENTIONS:
                    name = setup_name(implementation, convention, precision)
                    t = self.times.get(name)
                    if t is None:
                        continue
                    s = t["ns_per_ray"]
                    lines.append(f"| `{name}` | {format_ns(s['median'])} | {format_ns(s['min'])}–{format_ns(s['max'])} "
                                 f"| {s['median'] / baseline:.2f} |")
        return lines

    def fallback_table(self):
        lines = ["| convention / precision / ray set | rays with a fallback | roundings: fallbacks | "
                 "ties checked: fallbacks | locations: fallbacks |", "| --- | ---: | ---: | ---: | ---: |"]
        for ray_set in RAY_SETS:
            for precision in PRECISIONS:
                for convention in CONVENTIONS:
                    e = self.errors.get(("celldda-exact", convention, precision, ray_set))
                    if e is None:
                        continue
                    p = e["path_counts"]
                    lines.append(
                        f"| {convention} / {precision} / {ray_set} | {e['rays_with_fallback']} of {e['rays']} "
                        f"| {p['roundings']}: {p['rounding_fallbacks']} | {p['tie_checks']}: {p['tie_fallbacks']} "
                        f"| {p['locations']}: {p['location_fallbacks']} |")
        return lines

    def plot_points(self):
        """One point per implementation and precision: x = ns/step (cell, long), y = share of
        hard rays (cell) whose list differs."""
        points = []
        for precision in PRECISIONS:
            for implementation in IMPLEMENTATIONS:
                e = self.errors.get((implementation, "cell", precision, "hard"))
                x = self.step(implementation, "cell", precision, "long")
                if e is None or math.isnan(x):
                    continue
                points.append({"implementation": implementation, "precision": precision,
                               "ns_per_step": x, "differs": e["differs"], "rays": e["rays"]})
        return points


def write_plot(points, out_dir):
    data_path = os.path.join(out_dir, "time-vs-error.dat")
    # On a log scale a zero cannot be drawn: it goes at half of one ray's share, labelled "0".
    floor = min(50.0 / p["rays"] for p in points)
    max_x = max(p["ns_per_step"] for p in points)
    with open(data_path, "w") as f:
        for precision in PRECISIONS:
            f.write(f"# {precision}\n")
            for p in points:
                if p["precision"] != precision:
                    continue
                share = percent(p["differs"], p["rays"])
                label = f"{p['implementation']} {precision}" + (" (0)" if share == 0 else "")
                f.write(f"{p['ns_per_step']:.6g} {max(share, floor):.6g} \"{label}\"\n")
            f.write("\n\n")
    script = f"""
set terminal pngcairo size 1100,700 noenhanced font ",10"
set output "{os.path.join(out_dir, 'time-vs-error.png')}"
set title "Time per step (cell convention, long rays) against error (cell convention, hard rays)"
set xlabel "time per step, ns (median of repetitions)"
set ylabel "hard rays whose cell list differs from the exact one, % (log)"
set logscale y
set yrange [{floor / 2:.6g}:400]
set xrange [0:{max_x * 1.4:.6g}]
set grid
set key top left
plot "{data_path}" index 0 using 1:2 with points pt 7 ps 1.5 title "double", \\
     "" index 0 using 1:2:3 with labels left offset 1,0.7 rotate by 25 notitle, \\
     "" index 1 using 1:2 with points pt 9 ps 1.5 title "float", \\
     "" index 1 using 1:2:3 with labels left offset 1,-0.7 rotate by -25 notitle
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def add_target(targets, text, measured, met):
    targets.append({"target": text, "measured": measured, "met": bool(met)})


def targets_table(targets):
    lines = ["| target | measured | |", "| --- | --- | --- |"]
    for t in targets:
        lines.append(f"| {t['target']} | {t['measured']} | {'met' if t['met'] else '**missed**'} |")
    return lines


def tree_name(query, implementation, scene):
    return f"{query}/{implementation}/node/float/{scene}"


def format_count(value):
    return "—" if value is None else (f"{value:.3g}" if value < 1000 else f"{value:.0f}")


class TreeReport:
    """The tree benchmarks: times from celldda-bench, answers and steps from
    celldda-bench-tree-errors, joined by query, implementation and scene."""

    def __init__(self, times, data):
        self.times = times
        self.data = data
        self.results = {(r["query"], r["implementation"], r["scene"]): r for r in data["results"]}
        self.scenes = [scene["scene"] for scene in data["scenes"]]

    def ns(self, query, implementation, scene):
        figures = self.times.get(tree_name(query, implementation, scene))
        return figures["ns_per_ray"]["median"] if figures else float("nan")

    @staticmethod
    def steps(result):
        if result is None or result["nodes_per_ray"] is None:
            return None
        return result["nodes_per_ray"] + result["voxels_per_ray"]

    def ratios(self, query, implementation):
        baseline = TREE_BASELINES[query]
        return [(self.ns(query, implementation, scene) / self.ns(query, baseline, scene), scene)
                for scene in self.scenes]

    def evaluate_targets(self, targets):
        celldda = [(k, r) for k, r in self.results.items() if k[1].startswith("celldda-")]
        differing = [(k, r["differs"]) for k, r in celldda if r["differs"] > 0]
        total = sum(r["rays"] for _, r in celldda)
        add_target(targets, "trees: celldda's answers (hierarchical through both adapters, and flat) equal the "
                   "brute force on every scene and query (index space, node convention, float)",
                   f"{sum(d for _, d in differing)} differing answers of {total}"
                   + ("" if not differing else " in " + ", ".join("/".join(k) for k, _ in differing)),
                   not differing)
        for query, implementation, bound, what in (
                ("first", "celldda-tree-nanovdb", 1.0, "first active voxel: celldda on the NanoVDB grid <= 1.0x "
                 "NanoVDB firstActive per ray, same grid and rays, every scene"),
                ("spans", "celldda-tree-openvdb", 0.5, "spans: celldda on the OpenVDB grid <= 0.5x OpenVDB "
                 "VolumeRayIntersector per ray, same grid and rays, every scene")):
            ratios = self.ratios(query, implementation)
            worst = max(ratios, key=lambda r: r[0] if not math.isnan(r[0]) else math.inf)
            add_target(targets, what, f"worst {worst[1]}: {worst[0]:.2f}x ("
                       + ", ".join(f"{scene} {ratio:.2f}" for ratio, scene in ratios) + ")",
                       all(ratio <= bound for ratio, _ in ratios))
        tree = self.steps(self.results.get(("spans", "celldda-tree-nanovdb", "near-empty")))
        flat = self.steps(self.results.get(("spans", "celldda-flat", "near-empty")))
        if tree is None or flat is None:
            add_target(targets, "near-empty: >= 100x fewer steps per ray than the flat voxel traversal",
                       "not measured", False)
        else:
            ratio = flat / tree if tree > 0 else math.inf
            add_target(targets, "near-empty: celldda's hierarchical traversal >= 100x fewer steps (nodes + voxels) "
                       "per ray than the flat voxel traversal (spans: the whole ray)",
                       f"{ratio:.0f}x fewer ({tree:.3g} vs {flat:.3g} a ray)", ratio >= 100)

    def scenes_table(self):
        lines = ["| scene | float grid traced | rays | leaves | active voxels | active tiles |",
                 "| --- | --- | ---: | ---: | ---: | ---: |"]
        for scene in self.data["scenes"]:
            lines.append(f"| {scene['scene']} | {scene['grid']} | {scene['rays']} | {scene['leaves']} "
                         f"| {scene['active_voxels']} | {scene['active_tiles']} |")
        return lines

    def table(self):
        lines = ["| benchmark | ns/ray median | spread min–max | vs baseline | nodes/ray | voxels/ray "
                 "| answered % | differs % | wrong % | time only % |",
                 "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for scene in self.scenes:
            for query in TREE_QUERIES:
                baseline = self.ns(query, TREE_BASELINES[query], scene)
                for implementation in TREE_IMPLEMENTATIONS[query]:
                    name = tree_name(query, implementation, scene)
                    t = self.times.get(name)
                    r = self.results.get((query, implementation, scene))
                    if t is None or r is None:
                        continue
                    f = t["ns_per_ray"]
                    n = r["rays"]
                    lines.append(
                        f"| `{name}` | {format_ns(f['median'])} | {format_ns(f['min'])}–{format_ns(f['max'])} "
                        f"| {f['median'] / baseline:.2f} | {format_count(r['nodes_per_ray'])} "
                        f"| {format_count(r['voxels_per_ray'])} | {format_percent(r['answered'], n)} "
                        f"| {format_percent(r['differs'], n)} | {format_percent(r['wrong'], n)} "
                        f"| {format_percent(r['time_only'], n)} |")
        return lines

    def plot_points(self):
        points = []
        for (query, implementation, scene), r in self.results.items():
            x = self.ns(query, implementation, scene)
            if not math.isnan(x):
                points.append({"query": query, "implementation": implementation, "scene": scene,
                               "ns_per_ray": x, "differs": r["differs"], "rays": r["rays"]})
        return points


def write_tree_plots(points, out_dir, scenes):
    """One figure per query, a panel per scene: x = ns per ray (log), y = share of rays whose
    answer differs (log, a zero drawn at the bottom edge), a labelled point per implementation."""
    files = []
    for query in TREE_QUERIES:
        mine = [p for p in points if p["query"] == query]
        if not mine:
            continue
        data_path = os.path.join(out_dir, f"time-vs-error-trees-{query}.dat")
        png = os.path.join(out_dir, f"time-vs-error-trees-{query}.png")
        floor = min(50.0 / p["rays"] for p in mine)
        shown = [scene for scene in scenes if any(p["scene"] == scene for p in mine)]
        with open(data_path, "w") as f:
            for scene in shown:
                f.write(f"# {scene}\n")
                for p in mine:
                    if p["scene"] != scene:
                        continue
                    share = percent(p["differs"], p["rays"])
                    label = p["implementation"] + (" (0)" if share == 0 else "")
                    colour = TREE_IMPLEMENTATIONS[query].index(p["implementation"]) + 1
                    f.write(f"{p['ns_per_ray']:.6g} {max(share, floor):.6g} \"{label}\" {colour}\n")
                f.write("\n\n")
        panels = []
        for index, scene in enumerate(shown):
            xs = [p["ns_per_ray"] for p in mine if p["scene"] == scene]
            panels.append(f"""
set title "{scene}"
set xrange [{min(xs) / 2:.6g}:{max(xs) * 30:.6g}]
plot "{data_path}" index {index} using 1:2:4 with points pt 7 ps 1.3 lc variable notitle, \\
     "" index {index} using 1:2:3 with labels left offset 0.7,0.4 rotate by 20 font ",8" notitle""")
        rows = (len(shown) + 2) // 3
        script = f"""
set terminal pngcairo size 1500,{430 * rows + 60} noenhanced font ",10"
set output "{png}"
set multiplot layout {rows},3 title "Trees, {query}: time per ray (log, median of repetitions) against rays whose answer differs from the brute force (%, log); node convention, float rays"
set logscale xy
set yrange [{floor / 2:.6g}:400]
set grid
set xlabel "ns per ray"
set ylabel "differs, %"
{"".join(panels)}
unset multiplot
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
        files.append(os.path.basename(png))
    return files


def tree_sections(tree_report, plots):
    return [
        "## Trees: first active voxel and spans on the generated scenes", "",
        "Scenes from celldda_scenes (tools/scenes) at their default sizes, built from the seed; rays in index "
        "space, float, node convention (voxel i is [i, i + 1), as OpenVDB and NanoVDB have it), three in four "
        "aimed at an active voxel or tile, the rest at the grown active box; each starts outside the tree and "
        "crosses it (bench/tree_scenes.cpp). Seed " + str(tree_report.data["seed"])
        + (" (quick run)" if tree_report.data["quick"] else "") + ".", "",
        *tree_report.scenes_table(), "",
        "Implementations: `celldda-tree-nanovdb|openvdb` are celldda's `tree::first_active` and "
        "`tree::for_each_span` through each adapter; `celldda-flat` is the core's exact voxel iterator over the "
        "ray clipped to the active voxels' bounding box (tiles included), each voxel looked up with an OpenVDB ValueAccessor's isValueOn; "
        "`nanovdb-first-active` is `nanovdb::firstActive`; `nanovdb-hdda` is `nanovdb::HDDA` driven by hand as "
        "firstActive drives it, probing the HDDA's own voxel instead of a nudged point; "
        "`openvdb-volume-ray-intersector` is `tools::VolumeRayIntersector::march`; `openvdb-volume-hdda` is "
        "`math::VolumeHDDA<FloatTree, Ray<double>, 2>::hits` with a ValueAccessor (both OpenVDB ones on "
        "`math::Ray<double>`, march runs of leaves and active tiles, not voxels). Baselines: the first active "
        "voxel against `nanovdb-first-active`, spans against `openvdb-volume-ray-intersector`, same scene and "
        "rays, same run.", "",
        "Steps (untimed, averaged over the rays): celldda: *nodes* the blocks visited above the voxels (children "
        "descended into, active tiles, inactive or absent blocks passed over whole), *voxels* the voxel entries "
        "stepped in leaves and expanded tiles; flat: the voxel entries stepped; NanoVDB: every isActive() its "
        "loop asks (a node above dim 1, else a voxel); VolumeHDDA: its DDA steps at every node level (it never "
        "looks at voxels); VolumeRayIntersector: not countable (its accessor is its own), —. Errors (untimed) "
        "against the oracle's brute force (oracle/trees TreeReference): *differs*: the answer is not the exact "
        "one (first: another voxel or none, or not the exact entry time correctly rounded; spans: another "
        "number of spans or an end not the exact time correctly rounded), in the precision the implementation "
        "computes in (double for OpenVDB's, float otherwise); *wrong*: the voxel or the number of spans; *time "
        "only*: the rest.", "",
        *tree_report.table(), "",
        *[f"![{p}]({p})" for p in plots], "",
        "A panel per scene; x: ns per ray (log); y: share of rays whose answer differs from the brute force "
        "(log; a share of zero is drawn at the bottom edge and labelled (0)); a point per implementation.", "",
    ]


def compare_table(report, label, other_times):
    """Per-step medians on the long rays beside another build's; each build's ratio to OpenVDB
    comes from its own run, the only figures of the two that are safely comparable."""
    lines = [f"The other build ran at another time on this shared machine: compare the ratios to "
             f"`{step_name(*BASELINE, 'long')}`, each from its own run.", "",
             f"| benchmark | {report.compiler} ns/step | vs OpenVDB | {label} ns/step | vs OpenVDB "
             f"| {label} / {report.compiler} |",
             "| --- | ---: | ---: | ---: | ---: | ---: |"]
    baseline = step_name(*BASELINE, "long")
    if baseline not in report.times or baseline not in other_times:
        return lines[:1]
    this_base = report.times[baseline]["ns_per_step"]["median"]
    other_base = other_times[baseline]["ns_per_step"]["median"]
    for implementation in IMPLEMENTATIONS:
        for precision in PRECISIONS:
            for convention in CONVENTIONS:
                name = step_name(implementation, convention, precision, "long")
                if name not in report.times or name not in other_times:
                    continue
                a = report.times[name]["ns_per_step"]["median"]
                b = other_times[name]["ns_per_step"]["median"]
                lines.append(f"| `{name}` | {format_ns(a)} | {a / this_base:.2f} | {format_ns(b)} "
                             f"| {b / other_base:.2f} | {b / a:.2f} |")
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--benchmarks", required=True)
    parser.add_argument("--errors", help="celldda-bench-errors' JSON: the traversal report")
    parser.add_argument("--tree-errors", help="celldda-bench-tree-errors' JSON: the tree report")
    parser.add_argument("--out", required=True)
    parser.add_argument("--compiler", required=True)
    parser.add_argument("--flags", default="", help="the compile flags, for the report's first line")
    parser.add_argument("--instructions", default="",
                        help="instructions.md beside the report (instructions per step under callgrind)")
    parser.add_argument("--instructions-missing", default="",
                        help="why there are no instruction counts (callgrind could not run the build)")
    parser.add_argument("--compare", action="append", default=[], metavar="LABEL=BENCHMARKS.json")
    args = parser.parse_args()
    if not args.errors and not args.tree_errors:
        parser.error("give --errors, --tree-errors or both")

    context, times = read_benchmarks(args.benchmarks)
    os.makedirs(args.out, exist_ok=True)
    targets = []
    report = None
    points = []
    errors_data = None
    if args.errors:
        errors_data, errors = read_errors(args.errors)
        report = Report(context, times, errors_data, errors, args.compiler)
        report.evaluate_targets()
        targets += report.targets
        points = report.plot_points()
        write_plot(points, args.out)
    tree_report = None
    tree_points = []
    tree_plots = []
    if args.tree_errors:
        with open(args.tree_errors) as f:
            tree_report = TreeReport(times, json.load(f))
        tree_report.evaluate_targets(targets)
        tree_points = tree_report.plot_points()
        tree_plots = write_tree_plots(tree_points, args.out, tree_report.scenes)
    comparisons = []
    for item in args.compare:
        label, path = item.split("=", 1)
        comparisons.append((label, read_benchmarks(path)[1]))

    seed = errors_data["seed"] if errors_data else tree_report.data["seed"]
    md = [
        "# celldda benchmark report", "",
        f"Compiler: {args.compiler}" + (f", flags `{args.flags}`" if args.flags else "") +
        f". Host: {context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs "
        f"at {context.get('mhz_per_cpu', '?')} MHz, load average {context.get('load_avg', '?')} at the start. "
        f"Seed {seed}. The machine is shared: compare ratios, not absolute times.", "",
        "## Targets", "", *targets_table(targets), "",
    ]
    if args.instructions:
        md += [f"Instructions and mispredicted branches per step, counted by callgrind (this machine has no "
               f"hardware counters): [{args.instructions}]({args.instructions}).", ""]
    elif args.instructions_missing:
        md += [f"No instructions per step in this report: {args.instructions_missing}.", ""]
    if report is not None:
        repetitions = max(len(f["ns_per_step"]["repetitions"]) for f in times.values() if "ns_per_step" in f)
        md += [
            f"Traversal benchmarks: ray counts {errors_data['ray_counts']}"
            f"{', quick run' if errors_data['quick'] else ''}, cap {errors_data['max_entries']} entries a ray. "
            f"Times: CPU time, median of {repetitions} repetitions (spread: min–max and interquartile range); "
            "ratios against `step/openvdb-dda/node/double/<same ray set>` from the same run.", "",
            "## Time and error, every implementation", "",
            "Implementations: `celldda-exact|fast|seed` are celldda::trace() in each mode; `openvdb-dda` is "
            "`openvdb::math::DDA<math::Ray<T>, 0>`, `nanovdb-dda` is `nanovdb::DDA<Ray<T>, Coord, 1>`, "
            "`nanovdb-hdda` is `nanovdb::HDDA<Ray<T>, Coord>` at dim 1; in cell convention the baselines "
            "trace the origin + 1/2 (added in T) in nodes, as the seed's recipe goes. Their stepping becomes "
            "entries the way a user writes it: first voxel entered at t0, each step's time() the exit of one "
            "voxel and the entry of the next, the last voxel left at t1.", "",
            "Errors (measured once against the exact oracle, untimed; shares of rays): *differs*: the list of "
            "cells, zero-length entries included, is not the exact one; *ignoring 0-length*: the same without "
            "the exact list's zero-length entries, the implementation's entries of those cells, and its own "
            "zero-length entries of cells the exact list lacks; *missing*: a cell the exact traversal holds for "
            "a positive length is not listed; *spurious*: a listed cell is not in the exact list; *cut*: "
            "truncated at the cap or rejected; *ulps*: a ray's time error is its worst entry's distance, in ulps "
            "of the ray's precision, from the correctly rounded exact t_enter and t_exit (entries of cells in "
            "the exact list); median ray and worst ray.", "",
            *report.main_table(), "",
            "## Set-up alone (short rays)", "",
            "celldda: validation (exact start and end cells) and the iterator's constructor; OpenVDB and "
            "NanoVDB: the Ray (inverse direction) and the DDA's init.", "",
            *report.setup_table(), "",
            "## Exact mode's fallbacks", "",
            "From `TraceResult::path_counts`: decisions taken, and how many needed the exact accumulator.", "",
            *report.fallback_table(), "",
            "## Time against error", "",
            "![time per step against error](time-vs-error.png)", "",
            "x: ns per step, cell convention, long rays; y: share of hard rays (cell convention) whose list "
            "differs, log scale; a share of zero is drawn at the bottom edge and labelled (0).", "",
        ]
        for label, other in comparisons:
            md += [f"## {label} beside {args.compiler}", "", *compare_table(report, label, other), ""]
    if tree_report is not None:
        md += tree_sections(tree_report, tree_plots)
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(args.out, "figures.json"), "w") as f:
        json.dump({"compiler": args.compiler, "context": context, "times": times,
                   "errors": errors_data, "tree_errors": tree_report.data if tree_report else None,
                   "targets": targets, "plot": points, "tree_plot": tree_points,
                   "comparisons": {label: other for label, other in comparisons}}, f, indent=1)
    for t in targets:
        print(f"{'met   ' if t['met'] else 'MISSED'} {t['target']}: {t['measured']}")


if __name__ == "__main__":
    main()
