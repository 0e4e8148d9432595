#!/usr/bin/env bash
# expect-output.sh REGEX... -- COMMAND...
# Passes when COMMAND exits with status 0 and its output (standard output and
# error together) matches every REGEX (bash extended regular expressions over
# the whole output: '.' matches a newline too).
set -uo pipefail
expected=()
while [[ $# -gt 0 && $1 != "--" ]]; do expected+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
out=$("$@" 2>&1)
rc=$?
echo "exit status $rc; output:"
echo "$out"
if [[ $rc -ne 0 ]]; then
  echo "FAIL: expected exit status 0"
  exit 1
fi
for re in "${expected[@]}"; do
  if ! [[ "$out" =~ $re ]]; then
    echo "FAIL: output does not match: $re"
    exit 1
  fi
done
echo "ok: exit status 0 and the output says what it should"
