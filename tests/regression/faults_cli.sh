#!/bin/sh
# Fault cases at the command line (docs/user-guide-errors.md): each ends with its stated message
# and exit code, and no run leaves a temporary file or an empty log.
# Usage: faults_cli.sh VELUM CASES_DIR OUT_DIR
set -u
velum=$1 cases=$2 out=$3
flag=$cases/flag-gravity-2d.toml cavity=$cases/lid-driven-cavity-2d.toml
rm -rf "$out" && mkdir -p "$out" || exit 1
fail() { echo "FAIL: $*"; [ -f "$out/err.txt" ] && cat "$out/err.txt"; exit 1; }
expect() { # expect RC TEXT COMMAND...: exit code RC and TEXT on stderr
  rc=$1 text=$2
  shift 2
  "$@" > "$out/stdout.txt" 2> "$out/err.txt"
  got=$?
  [ "$got" -eq "$rc" ] || fail "'$*' exited with $got, expected $rc"
  grep -qF -- "$text" "$out/err.txt" || fail "'$*' did not say: $text"
}

expect 2 "unknown command 'runn' (did you mean 'run'?)" "$velum" runn "$flag"
expect 105 "Value -1 not in range 0 to 4096" "$velum" run "$flag" --threads -1
[ "$(wc -c < "$out/err.txt")" -lt 200 ] || fail "--threads -1: a long message"
expect 2 "velum mesh line -n 2000000000: the mesh needs about 640 GB" \
  "$velum" mesh line -n 2000000000 -o "$out/line.vtu"
expect 2 "key 'fluid.grid.cells' = [100000, 100000]: the fluid grid needs about 1.8 TB" \
  "$velum" check "$cavity" --set "fluid.grid.cells=[100000,100000]"

# check estimates the grid instead of allocating it: 6000² cells (~6.5 GB in a run) under a
# 1 GB address-space limit.
(ulimit -v 1000000 && "$velum" check "$cavity" --set "fluid.grid.cells=[6000,6000]") \
  > "$out/stdout.txt" 2> "$out/err.txt" || fail "check of a 6000² grid allocated it"

# A file-size limit (ulimit -f): reported as a failed write, in log.txt too; no *.tmp.PID left.
(ulimit -f 100 && "$velum" run "$cavity" -o "$out/fsize" --set run.end_time=0.05 \
  --set "fluid.grid.cells=[128,128]") > /dev/null 2> "$out/err.txt"
rc=$?
[ "$rc" -eq 2 ] || fail "ulimit -f: exit code $rc, expected 2"
grep -q "File too large" "$out/err.txt" || fail "ulimit -f: no 'File too large'"
grep -q "File too large" "$out/fsize/log.txt" || fail "ulimit -f: log.txt lacks the message"
! ls "$out/fsize"/*.tmp.* > /dev/null 2>&1 || fail "ulimit -f: temporary files left"

# Two runs into one folder: the second is refused naming the first's PID.
"$velum" run "$flag" -o "$out/shared" --threads 1 --set run.end_time=1000 2> /dev/null &
pid=$!
i=0
while [ $i -lt 600 ] && [ ! -f "$out/shared/probes.csv" ]; do sleep 0.01; i=$((i + 1)); done
expect 2 "is in use by another velum run (PID $pid)" "$velum" run "$flag" -o "$out/shared"
kill -s TERM $pid
wait $pid
# Then the folder holds that run's outputs: refused, or cleared with --overwrite.
expect 2 "holds the outputs of an earlier run" "$velum" run "$flag" -o "$out/shared" \
  --set run.end_time=0.01
expect 0 "--overwrite: deleted" "$velum" run "$flag" -o "$out/shared" --set run.end_time=0.01 \
  --overwrite

# SIGTERM during set-up (a 700² sheet: seconds of set-up) ends the process at once.
cat > "$out/sheet.toml" << 'TOML'
dimension = 3
[run]
end_time = 1e-5
dt = 1e-5
[[membrane]]
substeps = 1
mesh = { kind = "rectangle", nx = 700, ny = 700 }
mass = { total = 1.0 }
  [[membrane.force]]
  style = "spring/linear"
  E = 1.0
  h = 1.0
TOML
"$velum" run "$out/sheet.toml" -o "$out/setup" --threads 1 2> "$out/err.txt" &
pid=$!
sleep 0.3
kill -s TERM $pid
wait $pid
rc=$?
[ "$rc" -eq 143 ] || fail "SIGTERM during set-up: exit code $rc, expected 143"
grep -q "SIGTERM during set-up: stopped" "$out/err.txt" || fail "no set-up message"
echo "OK: command-line fault cases"
