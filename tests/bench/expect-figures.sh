#!/usr/bin/env bash
# expect-figures.sh ROW-REGEX... -- BENCH-COMMAND...
# For the benchmarks' `--quick` CTest checks: passes when the command exits
# with status 0, every ROW-REGEX (grep -E) matches a line of its output (each
# case and stage the benchmark reports, with its figures), and no figure is
# NaN, infinite or negative. No speed is asserted.
set -uo pipefail
rows=()
while [[ $# -gt 0 && $1 != "--" ]]; do rows+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
out=$("$@" 2>&1)
rc=$?
echo "$out"
[[ $rc -eq 0 ]] || { echo "FAIL: exit status $rc"; exit 1; }
for re in "${rows[@]}"; do
  grep -Eq -- "$re" <<<"$out" || { echo "FAIL: no line matches: $re"; exit 1; }
done
if grep -Eiq -- '(^|[^a-z])(-?nan|-?inf(inity)?)([^a-z]|$)' <<<"$out"; then
  echo "FAIL: a figure is NaN or infinite"; exit 1
fi
if grep -Eq -- '(^|[ (])-[0-9]+(\.[0-9]+)?' <<<"$out"; then
  echo "FAIL: a negative figure:"; grep -E -- '(^|[ (])-[0-9]+(\.[0-9]+)?' <<<"$out"; exit 1
fi
echo "ok: every case reported, every figure finite and not negative"
