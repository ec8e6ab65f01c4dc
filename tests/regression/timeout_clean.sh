#!/bin/sh
# GNU timeout sends SIGTERM to the child and again to its process group: Velum must take the
# pair as one request (signal_handler.hpp) and stop cleanly every time: exit 143, a checkpoint,
# summary.json "interrupted", the interruption in log.txt.
# Usage: timeout_clean.sh VELUM CASE OUT_DIR RUNS [--set key=value ...]
set -u
velum=$1 case=$2 out=$3 runs=$4
shift 4
rm -rf "$out" && mkdir -p "$out" || exit 1
clean=0 i=1
while [ $i -le "$runs" ]; do
  d="$out/run$i"
  # The signal lands at a different point of the time loop on each run (0.6 s + i ms).
  timeout --preserve-status -s TERM "0.6$(printf %03d $i)" "$velum" run "$case" -o "$d" \
    --threads 1 --set run.end_time=1000 --set run.checkpoint_interval=0 "$@" 2> "$out/stderr$i.txt"
  rc=$?
  why=""
  [ "$rc" -eq 143 ] || why="exit code $rc"
  [ -z "$why" ] && { grep -q '"status": "interrupted"' "$d/summary.json" 2>/dev/null || why="summary.json not interrupted"; }
  [ -z "$why" ] && { ls "$d"/checkpoint_* > /dev/null 2>&1 || why="no checkpoint"; }
  [ -z "$why" ] && { grep -q "interrupted by SIGTERM" "$d/log.txt" || why="log.txt lacks the interruption"; }
  [ -z "$why" ] && { ! ls "$d"/*.tmp.* > /dev/null 2>&1 || why="temporary files left"; }
  if [ -z "$why" ]; then clean=$((clean + 1)); else echo "run $i: $why"; cat "$out/stderr$i.txt"; fi
  i=$((i + 1))
done
echo "$clean of $runs runs under timeout stopped cleanly"
[ "$clean" -eq "$runs" ]
