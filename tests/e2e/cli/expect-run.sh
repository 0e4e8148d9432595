#!/usr/bin/env bash
# expect-run.sh OUTDIR COMMAND...
# Runs COMMAND in a fresh OUTDIR; passes when it exits 0, prints the stage
# timing table, leaves at least one output file in OUTDIR and no temporary
# ".partial" file, and its images are not blank (PNG files over 20 kB:
# a uniform frame compresses to a few kB).
set -uo pipefail
dir=$1; shift
rm -rf "$dir"; mkdir -p "$dir"
out=$("$@" 2>&1); rc=$?
echo "$out"
[[ $rc -eq 0 ]] || { echo "FAIL: exit status $rc"; exit 1; }
[[ "$out" == *"tracking"*"render"* ]] || { echo "FAIL: no stage timings printed"; exit 1; }
files=$(find "$dir" -type f | sort)
[[ -n "$files" ]] || { echo "FAIL: nothing written to $dir"; exit 1; }
if find "$dir" -name '*.partial*' | grep -q .; then echo "FAIL: a .partial file is left"; exit 1; fi
for f in $files; do
  size=$(stat -c %s "$f")
  echo "wrote $f ($size bytes)"
  if [[ $f == *.png && $size -lt 20000 ]]; then echo "FAIL: $f looks blank"; exit 1; fi
done
echo "ok"
