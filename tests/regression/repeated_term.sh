#!/bin/sh
# One termination request delivered twice (GNU timeout: to the child, then to its group; a
# supervisor that repeats itself): two SIGTERMs less than a second apart are one request, and the
# run stops cleanly (signal_handler.hpp): gaps of 0, 10 and 50 ms, shorter than the time the case
# takes to write its checkpoint and outputs, so the second signal lands while the first is being
# handled.
# Usage: repeated_term.sh VELUM CASE OUT_DIR [--set key=value ...]
set -u
velum=$1 case=$2 out=$3
shift 3
rm -rf "$out" && mkdir -p "$out" || exit 1
for gap in 0 0.01 0.05; do
  d="$out/gap$gap"
  "$velum" run "$case" -o "$d" --threads 1 --set run.end_time=1000 --set run.probe_every=1 "$@" \
    2> "$out/stderr$gap.txt" &
  pid=$!
  i=0
  while [ $i -lt 600 ]; do
    if [ -f "$d/probes.csv" ] && [ "$(wc -l < "$d/probes.csv")" -ge 5 ]; then break; fi
    sleep 0.01
    i=$((i + 1))
  done
  kill -s TERM $pid
  sleep "$gap"
  kill -s TERM $pid 2> /dev/null
  wait $pid
  rc=$?
  fail() { echo "FAIL (gap $gap s): $*"; cat "$out/stderr$gap.txt"; exit 1; }
  [ "$rc" -eq 143 ] || fail "exit code $rc, expected 143"
  grep -q '"status": "interrupted"' "$d/summary.json" || fail "summary.json not interrupted"
  ls "$d"/checkpoint_* > /dev/null 2>&1 || fail "no checkpoint"
  grep -q "interrupted by SIGTERM" "$d/log.txt" || fail "log.txt lacks the interruption"
done
echo "OK: two SIGTERMs 0 to 50 ms apart stopped each run cleanly"
