#!/bin/sh
# Every validation case file passes `velum check`: validation/*/case.toml as it is, and each run
# of validation/*/variants.toml (its `set` entries as --set arguments, on the case file the run
# names with `case`, else case.toml). The variants need python3 (tomllib, 3.11+); without it
# only the case files are checked.
# Usage: validation_cases_check.sh VELUM VALIDATION_DIR
set -u
velum=$1
dir=$2
failed=0
checked=0
for f in "$dir"/*/case.toml; do
  if ! "$velum" check "$f" >/dev/null; then
    echo "FAIL: velum check $f"
    failed=$((failed + 1))
  fi
  checked=$((checked + 1))
done
py=$(command -v python3 || true)
if [ -n "$py" ] && "$py" -c 'import tomllib' 2>/dev/null; then
  tab=$(printf '\t')
  # One line per run: name, case file, then the --set values, tab-separated.
  runs=$("$py" - "$dir" <<'PY'
import pathlib, sys, tomllib
for v in sorted(pathlib.Path(sys.argv[1]).glob("*/variants.toml")):
    for r in tomllib.loads(v.read_text())["run"]:
        print("\t".join([f"{v.parent.name}/{r['name']}", str(v.parent / r.get("case", "case.toml"))] + r["set"]))
PY
) || { echo "FAIL: a variants.toml does not parse"; exit 1; }
  old_ifs=$IFS
  while IFS=$tab read -r line; do
    IFS=$tab
    # shellcheck disable=SC2086
    set -- $line
    IFS=$old_ifs
    name=$1
    file=$2
    shift 2
    args=""
    n=0
    for s in "$@"; do
      n=$((n + 1))
      args="$args --set \"\$s$n\""
      eval "s$n=\$s"
    done
    if ! eval "\"\$velum\" check \"\$file\" $args" >/dev/null; then
      echo "FAIL: velum check $file, variant $name"
      failed=$((failed + 1))
    fi
    checked=$((checked + 1))
  done <<EOR
$runs
EOR
  IFS=$old_ifs
else
  echo "python3 with tomllib not found: variants.toml not checked"
fi
echo "$checked case files and variants checked, $failed failed"
[ "$failed" -eq 0 ]
