#!/usr/bin/env python3
"""A deliberately broken gate candidate: answers through `celldda trace` (a correct candidate),
then misbehaves in one way on the rays it picks.

    misbehaving_candidate.py BEHAVIOUR TOOL [TOOL ARGUMENTS...]

It reads all its input (the gate closes it after each batch), has TOOL trace it, and prints
the answers in order, except on a picked ray (its line's CRC-32 is a multiple of 64, so the
same rays are picked in every process, whatever the batch):
  crash       dies of SIGSEGV before that ray's answer
  hang        sleeps in a child process (killed only with its process group)
  garbage     prints a line that is not the trace format before that ray's answer
  renumber    numbers that ray's answer one too high
  duplicate   prints that ray's answer twice
  too-few     answers only the first 10 rays of its input, then exits 0
"""
import os
import signal
import subprocess
import sys
import zlib


def answers(text):
    """The tool's output split into one list of lines per ray."""
    out, current = [], None
    for line in text.splitlines():
        if line.startswith("ray ") or line.startswith("error "):
            current = [line]
            out.append(current)
        else:
            current.append(line)
    return out


def picked(line):
    return zlib.crc32(line.encode()) % 64 == 0


def main():
    behaviour, tool = sys.argv[1], sys.argv[2:]
    lines = [line for line in sys.stdin.read().splitlines() if line.strip() and not line.startswith("#")]
    traced = subprocess.run(tool, input="\n".join(lines) + "\n", capture_output=True, text=True)
    for n, (line, answer) in enumerate(zip(lines, answers(traced.stdout))):
        if behaviour == "too-few" and n == 10:
            return 0
        if picked(line):
            sys.stdout.flush()
            if behaviour == "crash":
                os.kill(os.getpid(), signal.SIGSEGV)
            elif behaviour == "hang":
                subprocess.run(["sleep", "3600"])
            elif behaviour == "garbage":
                print("progress: 50%")
            elif behaviour == "renumber":
                head = answer[0].split(" ")
                head[1] = str(n + 1)
                answer = [" ".join(head)] + answer[1:]
            elif behaviour == "duplicate":
                print("\n".join(answer))
        print("\n".join(answer))
    return 0


if __name__ == "__main__":
    sys.exit(main())
