#!/usr/bin/env bash
# Checks scripts/mutants itself, on the patches in script_checks/ and one real mutant, with the
# tests limited to a few fast unit tests (it reuses build-mutants/, so after one full campaign
# it takes a minute or two):
#   - a mutant that survives and is not marked equivalent makes it exit 1;
#   - the same mutant marked `Equivalent: <reason>` is not run unless asked (--check-equivalents),
#     and then honoured: exit 0;
#   - `Equivalent:` without a reason, and a patch that does not apply, are errors (exit 2),
#     not kills;
#   - a mutant that a test kills is reported killed, naming that test: exit 0.
#   tests/mutants/check_mutants_script.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
checks=tests/mutants/script_checks
log=$(mktemp)
trap 'rm -f "$log"' EXIT
failures=0

# expect <exit status> <regex the output must match> <scripts/mutants arguments...>
expect() {
  local status=$1 pattern=$2
  shift 2
  local rc=0
  scripts/mutants --tests '^Rejection' "$@" >"$log" 2>&1 || rc=$?
  if [ "$rc" != "$status" ] || ! grep -Eq "$pattern" "$log"; then
    echo "FAIL: scripts/mutants $* exited $rc (expected $status) or printed no /$pattern/:"
    tail -20 "$log"
    failures=$((failures + 1))
  else
    echo "ok: scripts/mutants $* -> exit $rc"
  fi
}

expect 1 'comment-unmarked +[0-9]+ s  SURVIVED' --mutants "$checks" --only comment-unmarked
expect 2 'comment-equivalent is marked equivalent, not run' --mutants "$checks" --only comment-equivalent
expect 0 'EQUIVALENT \(survived: a comment is not compiled\)' --mutants "$checks" --only comment-equivalent \
  --check-equivalents
expect 2 'marked Equivalent without a reason' --mutants "$checks" --only equivalent-without-reason
expect 2 'ERROR +the patch does not apply' --mutants "$checks" --only does-not-apply
expect 0 'point-ray-rejected +[0-9]+ s  KILLED +\(stage (unit|known killer)\) by Rejection' --only point-ray-rejected
[ "$failures" = 0 ] && echo "scripts/mutants: all checks passed"
exit $((failures > 0))
