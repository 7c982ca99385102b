#!/usr/bin/env python3
"""celldda's mutation campaign: scripts/mutants runs it (see that file for the options).

Each patch in the mutants folder is one change to lib/ (tests/mutants/README.md has the format).
The campaign keeps a scratch copy of the working tree and one build folder in it, applies the
patches one at a time to that copy, builds and runs the default tests (those of
`ctest --preset release`) against each, and restores the file afterwards.

A mutant is killed when a test fails (a timeout counts: a hang is observable). To be fast, a
mutant's tests run in stages, cheapest build first, and a mutant's run stops after the stage
that killed it, that stage after its first failing test; the report names the tests that
failed. A mutant that survives all stages ran every default test. Exit status: 0 when every
mutant was killed or is marked equivalent with a reason, 1 when any other survived, 2 for an
error (bad arguments, a patch that does not apply or does not build, an unmarked-equivalent
mutant that is killed, or a baseline that fails without any mutant).
"""

import argparse
import fcntl
import filecmp
import fnmatch
import json
import os
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Stages in order: the targets a stage builds, the binaries (relative to the build folder)
# whose tests it runs (both may be shell patterns), and a pattern of test names it takes
# whatever they run. A test belongs to the stage its name matches, else to the last stage
# whose binaries its command names, else to the final stage, which builds everything and runs
# the rest: every default test runs in exactly one stage, and only after its binaries were
# rebuilt for the mutant.
# The unit stage builds only binaries without OpenVDB (seconds to rebuild), and most mutants die
# there. The peer tests (seed mode against OpenVDB's own DDA, which is what catches a seed
# mutant; only OpenVDB's math headers) come next, then the tool, whose grid commands include
# all of OpenVDB: a mutant killed by the unit or peer tests never pays for rebuilding those.
# The outside-candidate tests run the gate too but take minutes (Python candidates, timeouts):
# they come after the properties. A target this configuration lacks is left out.
@dataclass
class Stage:
    name: str
    targets: list
    binaries: list
    names: str = ""


STAGES = [
    Stage("unit", ["celldda_test_*", "celldda_world_tests", "celldda_points_tests",
                   "celldda_allocation_test"],
          ["tests/celldda_test_*", "tests/world/celldda_world_tests",
           "tests/points/celldda_points_tests", "tests/celldda_allocation_test"]),
    Stage("peers", ["celldda_peer_tests"], ["tests/peers/celldda_peer_tests"]),
    Stage("tool", ["celldda_tool"], ["tools/celldda"]),
    Stage("gate", ["celldda-gate", "celldda-oracle"],
          ["oracle/gate/celldda-gate", "oracle/celldda-oracle"]),
    Stage("props", ["celldda_props", "fuzz_trace_robust", "fuzz_trace_vs_oracle", "fuzz_trace_text"],
          ["props/celldda_props", "fuzz-replay/fuzz_trace_robust",
           "fuzz-replay/fuzz_trace_vs_oracle", "fuzz-replay/fuzz_trace_text"]),
    Stage("candidates", ["celldda-gate", "celldda_tool"], [], r"^gate\.candidate\."),
]
FINAL_STAGE = "rest"

# Tests of the mutants themselves, not of the library: mutants.every_patch_applies checks that
# each patch applies to the source, and on a mutated copy the mutant's own patch (and any that
# shares its lines) no longer does, so it would fail for every mutant and "kill" it, hiding
# whether any test of the library does. The campaign leaves them out.
NOT_LIBRARY_TESTS = re.compile(r"^mutants\.")

# Tests that take at most QUICK_TEST_SECONDS unmutated run first in their stage, with a
# timeout of QUICK_TEST_TIMEOUT: ten times their time, so that a mutant that makes one loop
# (an exact search that no longer converges) costs half a minute, not the slow tests' limit.
QUICK_TEST_SECONDS = 3
QUICK_TEST_TIMEOUT = 30


@dataclass
class Mutant:
    """One patch file: the rule it breaks and, when it cannot change behaviour, why."""
    path: str
    description: str
    equivalent: str = ""
    killed_by: list = field(default_factory=list)  # tests that killed it before (Killed-by:)
    outcome: str = ""                           # killed, survived, error
    detail: str = ""                            # the stage that killed it, or the error
    killers: list = field(default_factory=list)
    seconds: float = 0.0

    @property
    def name(self):
        return os.path.basename(self.path)[: -len(".patch")]


class CampaignError(Exception):
    """A failure of the campaign itself, not a verdict on a mutant."""


def log(message):
    print(message, flush=True)


def run(command, cwd, quiet=True, check=True):
    """Runs a command; its output goes to the caller only when it fails (or quiet is False)."""
    result = subprocess.run(command, cwd=cwd, text=True, stdout=subprocess.PIPE if quiet else None,
                            stderr=subprocess.STDOUT if quiet else None)
    if check and result.returncode != 0:
        raise CampaignError("`%s` failed (exit %d)%s" % (" ".join(command), result.returncode,
                            ":\n" + result.stdout[-4000:] if quiet and result.stdout else ""))
    return result


def read_mutant(path):
    """Reads the `Mutant:` and `Equivalent:` lines before the diff."""
    description, equivalent, marked, killed_by = "", "", False, []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("--- ") or line.startswith("diff "):
                break
            if line.startswith("Mutant:"):
                description = line[len("Mutant:"):].strip()
            elif line.startswith("Equivalent:"):
                marked, equivalent = True, line[len("Equivalent:"):].strip()
            elif line.startswith("Killed-by:"):
                killed_by += line[len("Killed-by:"):].split()
    if not description:
        raise CampaignError("%s has no `Mutant: <the rule it breaks>` line" % path)
    if marked and not equivalent:
        raise CampaignError("%s is marked Equivalent without a reason" % path)
    return Mutant(path, description, equivalent, killed_by)


def test_id(name):
    """A test's name without the comment CMake's gtest_discover_tests appends to a
    value-parameterized test's name ("  # GetParam() = ..."): one token, as a Killed-by: line
    holds it."""
    return name.split("  # ", 1)[0]


def record_killers(mutant):
    """Writes the tests that killed the mutant into its patch's Killed-by: line (before the
    diff), so that the next campaign builds and runs them first."""
    with open(mutant.path, encoding="utf-8") as f:
        lines = f.readlines()
    diff = next(i for i, line in enumerate(lines) if line.startswith(("--- ", "diff ")))
    header = [line for line in lines[:diff] if not line.startswith("Killed-by:")]
    while header and not header[-1].strip():
        header.pop()
    header.append("Killed-by: %s\n" % " ".join(test_id(name) for name in mutant.killers))
    with open(mutant.path, "w", encoding="utf-8") as f:
        f.writelines(header + ["\n"] + lines[diff:])


def patched_files(patch):
    """The files a patch changes (its `+++ b/...` lines)."""
    with open(patch, encoding="utf-8") as f:
        return [line[len("+++ b/"):].strip() for line in f if line.startswith("+++ b/")]


class Campaign:
    def __init__(self, args):
        self.args = args
        self.work = os.path.abspath(args.work)
        self.source = os.path.join(self.work, "src")
        self.build = os.path.join(self.source, "build")     # the release preset's folder
        self.lock = os.environ.get("CELLDDA_BUILD_LOCK", "")
        # The scratch copy may lie inside the project's own worktree (build-mutants/ does): git
        # must not find that repository, or it would apply patches relative to its top.
        self.git_apply = ["git", "apply"]
        os.environ["GIT_CEILING_DIRECTORIES"] = self.work
        self.stage_tests = {}                                 # stage name -> [(number, name)]
        self.test_binaries = {}  # test_id(name) -> (number, [binary], the name as ctest has it)
        self.timeout = 0
        self.durations = {}                                   # test name -> unmutated seconds
        self.lock_wait = 0.0                                  # seconds spent waiting to build
        self.targets = set()                                  # the build folder's targets

    # --- the scratch copy --------------------------------------------------------------------

    def sync(self):
        """Makes the scratch copy equal the working tree (tracked and unignored files). Only
        changed files are rewritten, so the build folder rebuilds only what changed."""
        listing = run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                      ROOT).stdout
        for relative in filter(None, listing.split("\0")):
            self.restore(relative)

    def restore(self, relative):
        original = os.path.join(ROOT, relative)
        copy = os.path.join(self.source, relative)
        if not os.path.isfile(original):
            return
        if os.path.isfile(copy) and filecmp.cmp(original, copy, shallow=False):
            return
        os.makedirs(os.path.dirname(copy), exist_ok=True)
        shutil.copyfile(original, copy)   # a fresh mtime: the build sees the change
        shutil.copymode(original, copy)

    # --- building and testing ----------------------------------------------------------------

    def configure(self):
        if os.path.isfile(os.path.join(self.build, "build.ninja")):
            return
        command = ["cmake", "--preset", "release"]
        if shutil.which("ccache"):
            # Restoring a file after a mutant rebuilds its dependents: ccache makes that a copy.
            command.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        run(command, self.source)

    def list_targets(self):
        listing = run(["ninja", "-C", self.build, "-t", "targets", "all"], self.source).stdout
        self.targets = {line.split(":")[0] for line in listing.splitlines()}

    def compile(self, targets, outputs=()):
        """Builds the targets (shell patterns; none: everything), or only these files."""
        command = ["cmake", "--build", self.build, "-j", str(self.args.jobs)]
        if outputs:
            command += ["--target"] + sorted(os.path.relpath(o, self.build) for o in outputs)
        elif targets:
            command += ["--target"] + sorted({t for pattern in targets
                                              for t in fnmatch.filter(self.targets, pattern)})
        if not self.lock:
            return run(command, self.source, check=False)
        # Builds shared with other jobs wait for the lock; the wait is reported apart, since it
        # measures the other jobs, not the campaign.
        with open(self.lock, "a") as lock:
            waiting = time.monotonic()
            fcntl.flock(lock, fcntl.LOCK_EX)
            self.lock_wait += time.monotonic() - waiting
            try:
                return run(command, self.source, check=False)
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    def binaries_of(self, tokens):
        """The files of this build folder that a test's command runs and the build makes: the
        command itself, or a -DTOOL=<path> of a cmake -P check. Paths that are not build
        targets (an output folder, a scene folder) are left out: building them would fail."""
        paths = [t.split("=", 1)[1] if t.startswith("-D") and "=" in t else t for t in tokens]
        return [p for p in paths if p.startswith(self.build + os.sep) and
                os.path.relpath(p, self.build) in self.targets]

    def list_tests(self):
        """Assigns every selected default test to its stage, by the binaries its command runs."""
        listing = json.loads(run(["ctest", "--test-dir", self.build, "--show-only=json-v1"],
                                 self.source).stdout)
        selected = re.compile(self.args.tests) if self.args.tests else None
        names = [stage.name for stage in STAGES] + [FINAL_STAGE]
        self.stage_tests = {name: [] for name in names}
        for number, test in enumerate(listing["tests"], 1):
            if (selected and not selected.search(test["name"])) or NOT_LIBRARY_TESTS.search(test["name"]):
                continue
            tokens = test.get("command") or []
            self.test_binaries[test_id(test["name"])] = (number, self.binaries_of(tokens), test["name"])
            stage = FINAL_STAGE
            for candidate in STAGES:
                paths = [os.path.join(self.build, b) for b in candidate.binaries]
                if any(fnmatch.fnmatchcase(b, p) for b in self.binaries_of(tokens) for p in paths):
                    stage = candidate.name
            for candidate in STAGES:
                if candidate.names and re.search(candidate.names, test["name"]):
                    stage = candidate.name
            self.stage_tests[stage].append((number, test["name"]))
        if not any(self.stage_tests.values()):
            raise CampaignError("no default test matches --tests %s" % self.args.tests)

    def run_tests(self, stage, tests, timeout, stop_on_failure=False):
        """Runs some of a stage's tests under one per-test timeout (0: none); returns the names
        of those that failed (timeouts included) and each test's seconds. With stop_on_failure
        no test starts after one failed (a mutant is killed by one; the rest would only cost
        time, a timeout each when the mutant makes them loop)."""
        junit = os.path.join(self.work, "ctest-%s.xml" % stage)
        if os.path.exists(junit):
            os.remove(junit)
        command = ["ctest", "--test-dir", self.build, "-j", str(self.args.jobs),
                   "--output-junit", junit, "-I", "0,0,0," + ",".join(str(n) for n, _ in tests)]
        if timeout:
            command += ["--timeout", str(timeout)]
        if stop_on_failure:
            command.append("--stop-on-failure")
        run(command, self.source, check=False)
        if not os.path.isfile(junit):
            raise CampaignError("ctest wrote no results for stage %s" % stage)
        failed, seconds = [], {}
        for case in ElementTree.parse(junit).getroot().iter("testcase"):
            seconds[case.get("name")] = float(case.get("time") or 0)
            if case.get("status") == "fail" or case.find("failure") is not None:
                failed.append(case.get("name"))
        missing = [name for _, name in tests if name not in seconds]
        if missing and not failed:
            raise CampaignError("ctest did not run %s" % ", ".join(missing))
        return failed, seconds

    def run_stage(self, stage):
        """Runs a stage's tests against a mutant, the quick ones first (a hang among them is
        found at their short timeout), until one fails; returns the names of those that failed
        (the first, and any that were running beside it)."""
        tests = self.stage_tests[stage]
        quick = [t for t in tests if self.durations[t[1]] <= QUICK_TEST_SECONDS]
        slow = [t for t in tests if self.durations[t[1]] > QUICK_TEST_SECONDS]
        for group, timeout in ((quick, QUICK_TEST_TIMEOUT), (slow, self.timeout)):
            if group:
                failed, _ = self.run_tests(stage, group, timeout, stop_on_failure=True)
                if failed:
                    return failed
        return []

    def run_known_killers(self, mutant):
        """The tests that killed this mutant before (its Killed-by: lines), built alone (only
        their binaries) and run first: when one fails again the mutant is killed at the cost of
        one small build. When none does (the tests changed), the stages decide, as without."""
        known = [name for name in mutant.killed_by if name in self.test_binaries]
        binaries = sorted({b for name in known for b in self.test_binaries[name][1]})
        if not binaries or self.compile([], binaries).returncode != 0:
            return False
        tests = [(self.test_binaries[name][0], self.test_binaries[name][2]) for name in known]
        quick = all(self.durations[name] <= QUICK_TEST_SECONDS for _, name in tests)
        failed, _ = self.run_tests("known-killers", tests,
                                   QUICK_TEST_TIMEOUT if quick else self.timeout,
                                   stop_on_failure=True)
        if failed:
            mutant.outcome, mutant.detail, mutant.killers = "killed", "known killer", failed
        return bool(failed)

    def stages(self):
        return [(stage.name, stage.targets) for stage in STAGES] + [(FINAL_STAGE, [])]

    # --- the campaign ------------------------------------------------------------------------

    def baseline(self):
        """Builds everything and runs every selected test without a mutant: they must pass, or
        a failure would be blamed on each mutant. Their times set the per-test timeout."""
        log("celldda mutants: building the unmutated copy in %s" % self.build)
        self.configure()
        built = self.compile([])
        if built.returncode != 0:
            raise CampaignError("the unmutated copy does not build:\n" + built.stdout[-4000:])
        self.list_targets()
        self.list_tests()
        started = time.monotonic()
        for stage, _ in self.stages():
            if not self.stage_tests[stage]:
                continue
            failed, seconds = self.run_tests(stage, self.stage_tests[stage], 0)
            if failed:
                raise CampaignError("without any mutant these tests fail: " + ", ".join(failed))
            self.durations.update(seconds)
        slowest = max(self.durations.values(), default=0)
        # A mutant that only slows a test down is not what the campaign looks for, one that loops
        # forever is (a kill). Other jobs on the machine can slow a test several times over, so
        # the limit for the slow tests is ten times the slowest test here, and at least a minute;
        # the quick ones get QUICK_TEST_TIMEOUT.
        self.timeout = max(60, int(10 * slowest) + 1)
        quick = sum(seconds <= QUICK_TEST_SECONDS for seconds in self.durations.values())
        log("celldda mutants: %d tests pass unmutated in %.0f s (timeout per test %d s for the %d "
            "quick ones, %d s for the others)" %
            (len(self.durations), time.monotonic() - started, QUICK_TEST_TIMEOUT, quick,
             self.timeout))

    def run_mutant(self, mutant):
        started = time.monotonic()
        files = patched_files(mutant.path)
        check = run(self.git_apply + ["--check", mutant.path], self.source, check=False)
        if check.returncode != 0 or not files:
            mutant.outcome, mutant.detail = "error", "the patch does not apply: " + check.stdout.strip()
            return
        try:
            run(self.git_apply + [mutant.path], self.source)
            if self.run_known_killers(mutant):
                return
            for stage, targets in self.stages():
                if not self.stage_tests[stage]:
                    continue
                built = self.compile(targets)
                if built.returncode != 0:
                    mutant.outcome = "error"
                    mutant.detail = "the mutant does not build (stage %s)" % stage
                    return
                failed = self.run_stage(stage)
                if failed:
                    mutant.outcome, mutant.detail, mutant.killers = "killed", stage, failed
                    return
            mutant.outcome = "survived"
        finally:
            for relative in files:
                self.restore(relative)
            mutant.seconds = time.monotonic() - started

    def report(self, mutants, seconds):
        """Prints and writes the verdicts; returns the exit status."""
        lines = []
        for m in mutants:
            if m.outcome == "killed":
                verdict = "KILLED   (stage %s) by %s" % (m.detail, ", ".join(m.killers))
                if m.equivalent:
                    verdict += "  -- but it is marked equivalent: the mark is wrong"
            elif m.outcome == "survived":
                verdict = ("EQUIVALENT (survived: %s)" % m.equivalent if m.equivalent
                           else "SURVIVED")
            else:
                verdict = "ERROR    " + m.detail
            lines.append("%-48s %5.0f s  %s\n    breaks: %s" % (m.name, m.seconds, verdict,
                                                                m.description))
        killed = sum(m.outcome == "killed" for m in mutants)
        equivalent = sum(m.outcome == "survived" and bool(m.equivalent) for m in mutants)
        survivors = [m.name for m in mutants if m.outcome == "survived" and not m.equivalent]
        errors = [m.name for m in mutants if m.outcome == "error" or
                  (m.outcome == "killed" and m.equivalent)]
        judged = len(mutants) - equivalent
        lines.append("")
        lines.append("mutation score: %d of %d non-equivalent mutants killed (%.1f%%); "
                     "%d marked equivalent; %d survived; %d errors; %.1f min (%.1f min of it "
                     "waiting for the build lock)" %
                     (killed, judged, 100.0 * killed / judged if judged else 100.0, equivalent,
                      len(survivors), len(errors), seconds / 60, self.lock_wait / 60))
        if survivors:
            lines.append("survivors: " + ", ".join(survivors))
        if errors:
            lines.append("errors: " + ", ".join(errors))
        text = "\n".join(lines) + "\n"
        with open(os.path.join(self.work, "mutants-report.txt"), "w", encoding="utf-8") as f:
            f.write(text)
        log("\n" + text + "(written to %s)" % os.path.join(self.work, "mutants-report.txt"))
        if errors:
            return 2
        return 1 if survivors else 0


def parse_arguments():
    parser = argparse.ArgumentParser(prog="scripts/mutants", description=(
        "Applies each lib/ mutant (tests/mutants/*.patch) to a scratch copy, builds it and runs "
        "the default tests; reports killed and surviving mutants and the tests that killed each."))
    parser.add_argument("--mutants", default=os.path.join(ROOT, "tests", "mutants"),
                        help="folder of patch files (default tests/mutants)")
    parser.add_argument("--only", action="append", default=[],
                        help="run only mutants whose file name contains this (repeatable)")
    parser.add_argument("--tests", default="",
                        help="run only the default tests whose name matches this regex")
    parser.add_argument("--work", default=os.path.join(ROOT, "build-mutants"),
                        help="scratch copy and its build folder (default build-mutants/)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel builds and tests (default 2)")
    parser.add_argument("--check-equivalents", action="store_true",
                        help="also run the mutants marked Equivalent (each costs a run of every "
                             "default test, and only shows that it still survives)")
    parser.add_argument("--record-killers", action="store_true",
                        help="write each killed mutant's killing tests into its patch's "
                             "Killed-by: line (they run first next time)")
    return parser.parse_args()


def main():
    args = parse_arguments()
    if args.jobs < 1 or not os.path.isdir(args.mutants):
        print("scripts/mutants: --jobs must be positive and --mutants a folder", file=sys.stderr)
        return 2
    try:
        patches = sorted(os.path.join(args.mutants, f) for f in os.listdir(args.mutants)
                         if f.endswith(".patch") and (not args.only or any(o in f for o in args.only)))
        if not patches:
            print("scripts/mutants: no mutant selected in %s" % args.mutants, file=sys.stderr)
            return 2
        mutants = [read_mutant(p) for p in patches]
        skipped = [m for m in mutants if m.equivalent and not args.check_equivalents]
        mutants = [m for m in mutants if m not in skipped]
        for mutant in skipped:
            log("celldda mutants: %s is marked equivalent, not run (--check-equivalents runs it)" %
                mutant.name)
        if not mutants:
            print("scripts/mutants: only mutants marked equivalent selected; add "
                  "--check-equivalents", file=sys.stderr)
            return 2
        campaign = Campaign(args)
        started = time.monotonic()
        os.makedirs(campaign.source, exist_ok=True)
        campaign.sync()
        campaign.baseline()
        for i, mutant in enumerate(mutants, 1):
            campaign.run_mutant(mutant)
            log("[%d/%d] %s: %s in %.0f s %s" % (i, len(mutants), mutant.name, mutant.outcome,
                                               mutant.seconds,
                                               ", ".join(mutant.killers) or mutant.detail))
            # At once, so that a run cut short keeps what it learned.
            if args.record_killers and mutant.outcome == "killed" and mutant.killers != mutant.killed_by:
                record_killers(mutant)
        return campaign.report(mutants, time.monotonic() - started)
    except CampaignError as error:
        print("scripts/mutants: %s" % error, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
