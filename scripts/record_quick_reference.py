#!/usr/bin/python3
"""Records the quick variants' regression values: validation/<case>/quick-reference.csv from the
rows of the last `velum validate --quick` (docs/validation/<case>-quick-rows.csv, full precision).

    build/velum validate --quick [CASE ...]
    scripts/record_quick_reference.py [--rows DIR] [--tolerance T] CASE ... | --all

Every row the quick run compared with a recorded value (column regression = 1, whether it passed,
failed or had no value yet) is written with Velum's value. A quantity already in the csv keeps
its kind and tolerance (set by hand where a row's run-to-run spread needs more); a new one gets
a relative tolerance T (default 1e-6), or an absolute T where its value is 0. Columns:
quantity, value, kind, tolerance, source (validation/<case>/reference.csv uses the same).
Re-record after a change that is meant to move the numbers, and say why in the commit.
"""
import argparse
import csv
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIELDS = ["quantity", "value", "kind", "tolerance", "source"]
SOURCE = "Velum: velum validate --quick"


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def record(case, rows_dir, tolerance):
    rows_path = os.path.join(rows_dir, f"{case}-quick-rows.csv")
    if not os.path.exists(rows_path):
        sys.exit(f"{rows_path}: no rows; run `build/velum validate --quick {case}` first")
    out_path = os.path.join(ROOT, "validation", case, "quick-reference.csv")
    old = {}
    if os.path.exists(out_path):
        old = {r["quantity"]: r for r in read_csv(out_path)}
    lines = []
    for r in read_csv(rows_path):
        if r["regression"] != "1":
            continue
        value = float(r["value"])
        if r["quantity"] in old:
            kind, tol = old[r["quantity"]]["kind"], old[r["quantity"]]["tolerance"]
        else:
            kind, tol = ("absolute" if value == 0.0 else "relative"), repr(tolerance)
        lines.append({"quantity": r["quantity"], "value": repr(value), "kind": kind,
                      "tolerance": tol, "source": SOURCE})
    if not lines:
        print(f"{case}: no regression rows; nothing recorded")
        return
    os.makedirs(os.path.dirname(out_path), exist_ok=True)
    with open(out_path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
        w.writeheader()
        w.writerows(lines)
    print(f"{out_path}: {len(lines)} values")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--all", action="store_true", help="every case with a quick rows file")
    ap.add_argument("--rows", default=os.path.join(ROOT, "docs", "validation"),
                    help="folder of <case>-quick-rows.csv (default: docs/validation)")
    ap.add_argument("--tolerance", type=float, default=1e-6,
                    help="tolerance of quantities not yet recorded (default 1e-6)")
    a = ap.parse_args()
    cases = a.cases
    if a.all:
        cases = sorted(n[: -len("-quick-rows.csv")] for n in os.listdir(a.rows)
                       if n.endswith("-quick-rows.csv"))
    if not cases:
        ap.error("name the cases, or --all")
    for c in cases:
        record(c, a.rows, a.tolerance)
    return 0


if __name__ == "__main__":
    sys.exit(main())
