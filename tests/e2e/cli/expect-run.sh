#!/usr/bin/env bash
# expect-run.sh OUTDIR CHECKER [CHECK-OPTION...] -- COMMAND...
# Runs COMMAND in a fresh OUTDIR; passes when it exits 0, prints the stage
# timing table, leaves no temporary ".partial" file, and CHECKER
# (te_check_outputs) reads every file back: PNGs decode at the frame size and
# are not blank, a video decodes the expected number of frames and matches
# the still of its last frame (CHECK-OPTIONs: --size WxH --images N
# --video-frames N).
set -uo pipefail
dir=$1; checker=$2; shift 2
check=()
while [[ $# -gt 0 && $1 != "--" ]]; do check+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
rm -rf "$dir"; mkdir -p "$dir"
out=$("$@" 2>&1); rc=$?
echo "$out"
[[ $rc -eq 0 ]] || { echo "FAIL: exit status $rc"; exit 1; }
[[ "$out" == *"tracking"*"render"* ]] || { echo "FAIL: no stage timings printed"; exit 1; }
[[ -n "$(find "$dir" -type f)" ]] || { echo "FAIL: nothing written to $dir"; exit 1; }
if [[ -n "$(find "$dir" -name '*.partial*')" ]]; then echo "FAIL: a .partial file is left"; exit 1; fi
"$checker" "$dir" "${check[@]}" || exit 1
echo "ok"
