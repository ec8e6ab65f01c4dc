#!/bin/sh
# A signal during `velum run`: the run finishes its step, writes a checkpoint, the
# outputs and summary.json (status "interrupted"), prints the command that resumes it and exits
# with 128 + signal; that command (end time shortened) then completes the run.
# Usage: interrupt_resume.sh VELUM CASE OUT_DIR SIGNAL(INT|TERM) EXPECTED_EXIT_CODE
set -u
velum=$1 case=$2 out=$3 sig=$4 expected=$5
fail() { echo "FAIL: $*"; cat "$out/stderr.txt"; exit 1; }
rm -rf "$out" && mkdir -p "$out" || exit 1
"$velum" run "$case" -o "$out/run" --threads 1 --set run.end_time=1000 --set run.probe_every=1 \
  2> "$out/stderr.txt" &
pid=$!
i=0
while [ $i -lt 600 ]; do
  if [ -f "$out/run/probes.csv" ] && [ "$(wc -l < "$out/run/probes.csv")" -ge 20 ]; then break; fi
  sleep 0.1
  i=$((i + 1))
done
kill -s "$sig" $pid
wait $pid
rc=$?
[ "$rc" -eq "$expected" ] || fail "exit code $rc, expected $expected"
grep -q '"status": "interrupted"' "$out/run/summary.json" || fail "summary.json not interrupted"
ls "$out/run"/checkpoint_* > /dev/null 2>&1 || fail "no checkpoint written"
grep -q "interrupted by SIG$sig" "$out/stderr.txt" || fail "no 'interrupted by SIG$sig' message"
cmd=$(grep -A1 "^velum: interrupted; resume with:" "$out/stderr.txt" | tail -n 1 | sed 's/^ *//')
case "$cmd" in "velum run "*) ;; *) fail "no resume command printed" ;; esac
t=$(sed -n 's/.*interrupted by SIG[A-Z]* at step [0-9]* (t = \([^ ]*\) s).*/\1/p' "$out/stderr.txt")
[ -n "$t" ] || fail "no interruption time printed"
end=$(awk "BEGIN { print $t + 0.01 }")
eval "\"\$velum\" ${cmd#velum } --set run.end_time=$end" 2> "$out/resume.txt" ||
  { cat "$out/resume.txt"; fail "the resume command failed"; }
grep -q '"status": "completed"' "$out/run/summary.json" || fail "resumed run did not complete"
grep -q "continuing from step" "$out/run/log.txt" || fail "log.txt lacks the restart"
echo "OK: $sig -> exit $rc, resumed from t = $t to $end"
