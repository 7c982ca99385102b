#!/usr/bin/env bash
# A fuzzing campaign with libFuzzer (clang): builds the targets with the "fuzz" preset unless
# --no-build, then runs each for --seconds from its corpus (fuzz/corpus/<target>/) with the
# dictionary, under a fixed libFuzzer seed (--seed, printed). New inputs go to a scratch
# folder, never into the tree; --merge then adds those that reach new coverage to the corpus
# (-merge=1), so it grows by what is new only. A crash, a leak, undefined behaviour or an
# input slower than --input-timeout fails the campaign; the input is kept and its replay
# command printed.
#   fuzz/run_campaign.sh [--seconds N] [--seed N] [--merge] [--no-build] [--input-timeout S]
#                        [--build-dir DIR] [target...]
# Defaults: 30 seconds a target, seed 1, all targets, build dir build-fuzz.
# Exit status: 0 when every target ran clean, 1 when one failed, 2 for bad arguments.
set -euo pipefail
self=$(realpath "$0")
cd "$(dirname "$self")/.."

seconds=30 seed=1 merge=0 build=1 input_timeout=10 build_dir=build-fuzz targets=()
usage() { sed -n '2,12p' "$self" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=${2:?}; shift ;;
    --seed) seed=${2:?}; shift ;;
    --merge) merge=1 ;;
    --no-build) build=0 ;;
    --input-timeout) input_timeout=${2:?}; shift ;;
    --build-dir) build_dir=${2:?}; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "run_campaign.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) targets+=("$1") ;;
  esac
  shift
done
# Every target is one fuzz/fuzz_<what>.cc, so the default list is read from the folder.
if [ ${#targets[@]} -eq 0 ]; then
  for source in fuzz/fuzz_*.cc; do targets+=("$(basename "$source" .cc)"); done
fi

if [ "$build" = 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz --target "${targets[@]}"
fi

campaign="$build_dir/campaign"
mkdir -p "$campaign/artifacts"
failed=0
for target in "${targets[@]}"; do
  binary="$build_dir/fuzz/$target"
  [ -x "$binary" ] || { echo "run_campaign.sh: $binary is not built" >&2; exit 2; }
  corpus="fuzz/corpus/$target"
  scratch="$campaign/$target"
  mkdir -p "$scratch"
  rm -f "$campaign/artifacts/$target-"*
  inputs=("$scratch" "$corpus")
  [ "$target" = fuzz_trace_text ] && inputs+=(oracle/cases tests/data/contract)
  echo "== $target: $seconds s, seed $seed"
  if ! "$binary" -seed="$seed" -max_total_time="$seconds" -timeout="$input_timeout" \
      -dict=fuzz/celldda.dict -artifact_prefix="$campaign/artifacts/$target-" \
      -print_final_stats=1 "${inputs[@]}" 2>"$campaign/$target.log"; then
    failed=1
    tail -n 40 "$campaign/$target.log"
    for artifact in "$campaign/artifacts/$target-"*; do
      [ -e "$artifact" ] && echo "== $target FAILED; replay: $binary $artifact"
    done
    continue
  fi
  grep -E "^Done|stat::number_of_executed_units|stat::new_units_added" "$campaign/$target.log" || true
  if [ "$merge" = 1 ]; then
    before=$(ls "$corpus" | wc -l)
    "$binary" -merge=1 "$corpus" "$scratch" 2>>"$campaign/$target.log"
    echo "== $target corpus: $before -> $(ls "$corpus" | wc -l) files"
  fi
done
exit "$failed"
