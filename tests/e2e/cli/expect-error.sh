#!/usr/bin/env bash
# expect-error.sh TEXT... -- COMMAND...
# Passes when COMMAND exits with a non-zero status and its standard error
# contains every TEXT (plain substrings).
set -uo pipefail
expected=()
while [[ $# -gt 0 && $1 != "--" ]]; do expected+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
err=$("$@" 2>&1 >/dev/null)
rc=$?
echo "exit status $rc; stderr:"
echo "$err"
if [[ $rc -eq 0 ]]; then
  echo "FAIL: expected a non-zero exit status"
  exit 1
fi
for text in "${expected[@]}"; do
  if [[ "$err" != *"$text"* ]]; then
    echo "FAIL: stderr does not contain: $text"
    exit 1
  fi
done
echo "ok: the error says what it should"
